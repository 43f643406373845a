<mujoco model="medium-1100007">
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
    <mesh name="obstacle_0_0" content_type="model/stl" file="obstacle_0_0.stl"/>
    <mesh name="obstacle_0_1" content_type="model/stl" file="obstacle_0_1.stl"/>
    <mesh name="obstacle_0_2" content_type="model/stl" file="obstacle_0_2.stl"/>
    <mesh name="obstacle_2" content_type="model/stl" file="obstacle_2.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_6" content_type="model/stl" file="obstacle_6.stl"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_22_0" content_type="model/stl" file="obstacle_22_0.stl"/>
    <mesh name="obstacle_22_1" content_type="model/stl" file="obstacle_22_1.stl"/>
    <mesh name="obstacle_22_2" content_type="model/stl" file="obstacle_22_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="5.4403 -4.669 0" quat="0.311619 0 0 -0.950207" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="5.4403 -4.669 0" quat="0.311619 0 0 -0.950207" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_0_2" class="obstacle" pos="5.4403 -4.669 0" quat="0.311619 0 0 -0.950207" type="mesh" mesh="obstacle_0_2"/>
    <geom name="obstacle_1" class="obstacle" size="0.3781 0.3664 0.3" pos="2.2311 -5.7465 0.3" quat="0.512631 0 0 0.858609" type="box"/>
    <geom name="obstacle_2" class="obstacle" pos="5.654 -2.3483 0" quat="0.752399 0 0 -0.658708" type="mesh" mesh="obstacle_2"/>
    <geom name="obstacle_3" class="obstacle" size="0.2328 0.3" pos="1.7912 5.0727 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="3.6657 -1.4214 0" quat="0.0552682 0 0 -0.998472" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="3.6657 -1.4214 0" quat="0.0552682 0 0 -0.998472" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.4186 0.3983 0.3" pos="-1.9427 2.218 0.3" quat="0.463815 0 0 0.885932" type="box"/>
    <geom name="obstacle_6" class="obstacle" pos="-3.9663 2.7863 0" quat="0.186351 0 0 0.982483" type="mesh" mesh="obstacle_6"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-2.1676 -7.5687 0" quat="0.227633 0 0 0.973747" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-2.1676 -7.5687 0" quat="0.227633 0 0 0.973747" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_8" class="obstacle" size="0.3746 0.3" pos="-2.9995 6.5757 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.6618 0.3" pos="6.2903 -2.1625 0.3" type="cylinder"/>
    <geom name="obstacle_10_0" class="obstacle" pos="1.7585 -5.9003 0" quat="0.348431 0 0 -0.937335" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="1.7585 -5.9003 0" quat="0.348431 0 0 -0.937335" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_11" class="obstacle" size="0.5833 0.2898 0.3" pos="5.0923 4.1704 0.3" quat="0.887295 0 0 0.461203" type="box"/>
    <geom name="obstacle_12" class="obstacle" pos="-5.3101 5.279 0" quat="0.491661 0 0 0.870787" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13" class="obstacle" size="0.4151 0.3634 0.3" pos="-6.5598 -4.224 0.3" quat="0.791156 0 0 0.611615" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.6225 0.3177 0.3" pos="6.1631 -7.9151 0.3" quat="0.998004 0 0 0.0631579" type="box"/>
    <geom name="obstacle_15" class="obstacle" pos="5.8217 -1.9608 0" quat="0.99206 0 0 -0.125766" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.1927 0.3" pos="-6.1829 1.8221 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" pos="3.9159 7.2628 0" quat="0.424895 0 0 0.905242" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18" class="obstacle" size="0.2393 0.1181 0.3" pos="3.8031 -1.4426 0.3" quat="0.136865 0 0 0.99059" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.3216 0.3" pos="6.6609 7.6038 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" size="0.2619 0.3" pos="-7.3351 0.2481 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" size="0.2927 0.2896 0.3" pos="-1.2553 0.2111 0.3" quat="0.974939 0 0 0.222473" type="box"/>
    <geom name="obstacle_22_0" class="obstacle" pos="-5.9933 -7.42 0" quat="0.808145 0 0 0.588983" type="mesh" mesh="obstacle_22_0"/>
    <geom name="obstacle_22_1" class="obstacle" pos="-5.9933 -7.42 0" quat="0.808145 0 0 0.588983" type="mesh" mesh="obstacle_22_1"/>
    <geom name="obstacle_22_2" class="obstacle" pos="-5.9933 -7.42 0" quat="0.808145 0 0 0.588983" type="mesh" mesh="obstacle_22_2"/>
    <geom name="obstacle_23" class="obstacle" size="0.7345 0.4921 0.3" pos="-2.7554 -3.6916 0.3" quat="0.427428 0 0 -0.904049" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="0.587 0.3" pos="2.2566 -5.565 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
