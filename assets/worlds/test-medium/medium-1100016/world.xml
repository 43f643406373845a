<mujoco model="medium-1100016">
  <compiler angle="radian" meshdir="meshes"/>

  <default>
    <default class="obstacle">
      <geom group="1" friction="0.8" rgba="0.55 0.45 0.35 1"/>
    </default>
    <default class="arena_wall">
      <geom type="box" group="1" rgba="0.6 0.6 0.65 1"/>
    </default>
  </default>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" markrgb="0.2 0.3 0.4" width="128" height="128"/>
    <material name="grid" texture="grid" texuniform="true" reflectance="0.1"/>
    <mesh name="obstacle_3_0" content_type="model/stl" file="obstacle_3_0.stl"/>
    <mesh name="obstacle_3_1" content_type="model/stl" file="obstacle_3_1.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_8_0" content_type="model/stl" file="obstacle_8_0.stl"/>
    <mesh name="obstacle_8_1" content_type="model/stl" file="obstacle_8_1.stl"/>
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="1.7539 0.075 0.3" pos="-4.0274 0.8892 0.3" quat="0.617764 0 0 -0.786363" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="1.368 0.075 0.3" pos="-2.909 5.4795 0.3" quat="0.617764 0 0 -0.786363" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="0.6858 0.3" pos="1.9076 -5.7895 0.3" type="cylinder"/>
    <geom name="obstacle_3_0" class="obstacle" pos="-1.4839 -3.6845 0" quat="0.605144 0 0 0.796116" type="mesh" mesh="obstacle_3_0"/>
    <geom name="obstacle_3_1" class="obstacle" pos="-1.4839 -3.6845 0" quat="0.605144 0 0 0.796116" type="mesh" mesh="obstacle_3_1"/>
    <geom name="obstacle_4_0" class="obstacle" pos="8.5847 -4.9715 0" quat="0.94143 0 0 0.337208" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="8.5847 -4.9715 0" quat="0.94143 0 0 0.337208" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.5856 0.4821 0.3" pos="-4.3923 1.0824 0.3" quat="0.298381 0 0 0.954447" type="box"/>
    <geom name="obstacle_6_0" class="obstacle" pos="-3.5911 -4.2913 0" quat="0.991208 0 0 -0.132311" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="-3.5911 -4.2913 0" quat="0.991208 0 0 -0.132311" type="mesh" mesh="obstacle_6_1"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-2.2835 0.1474 0" quat="0.712845 0 0 0.701322" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-2.2835 0.1474 0" quat="0.712845 0 0 0.701322" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_8_0" class="obstacle" pos="-4.7276 1.8547 0" quat="0.23031 0 0 0.973117" type="mesh" mesh="obstacle_8_0"/>
    <geom name="obstacle_8_1" class="obstacle" pos="-4.7276 1.8547 0" quat="0.23031 0 0 0.973117" type="mesh" mesh="obstacle_8_1"/>
    <geom name="obstacle_9" class="obstacle" size="0.3116 0.3" pos="-2.8179 -7.7235 0.3" type="cylinder"/>
    <geom name="obstacle_10_0" class="obstacle" pos="5.2445 -6.4848 0" quat="0.99677 0 0 -0.0803134" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="5.2445 -6.4848 0" quat="0.99677 0 0 -0.0803134" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_11" class="obstacle" size="0.7064 0.393 0.3" pos="1.8043 -5.7374 0.3" quat="0.94222 0 0 0.334995" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.5012 0.422 0.3" pos="5.2216 5.1922 0.3" quat="0.56369 0 0 0.825986" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.3371 0.3" pos="5.1566 -1.019 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="0.7091 0.3" pos="-6.4998 -1.0927 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" pos="-3.4567 5.6651 0" quat="0.416913 0 0 0.908946" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.4556 0.2431 0.3" pos="-0.5152 6.669 0.3" quat="0.709224 0 0 0.704984" type="box"/>
    <geom name="obstacle_17" class="obstacle" pos="1.1614 5.1423 0" quat="0.96129 0 0 0.275539" type="mesh" mesh="obstacle_17"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
