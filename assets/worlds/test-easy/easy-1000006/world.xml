<mujoco model="easy-1000006">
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
    <mesh name="obstacle_1_0" content_type="model/stl" file="obstacle_1_0.stl"/>
    <mesh name="obstacle_1_1" content_type="model/stl" file="obstacle_1_1.stl"/>
    <mesh name="obstacle_2_0" content_type="model/stl" file="obstacle_2_0.stl"/>
    <mesh name="obstacle_2_1" content_type="model/stl" file="obstacle_2_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.573 0.224 0.3" pos="-3.3037 0.3904 0.3" quat="0.945033 0 0 0.326974" type="box"/>
    <geom name="obstacle_1_0" class="obstacle" pos="2.8927 2.6668 0" quat="0.963704 0 0 0.266972" type="mesh" mesh="obstacle_1_0"/>
    <geom name="obstacle_1_1" class="obstacle" pos="2.8927 2.6668 0" quat="0.963704 0 0 0.266972" type="mesh" mesh="obstacle_1_1"/>
    <geom name="obstacle_2_0" class="obstacle" pos="-0.6409 4.7541 0" quat="0.641572 0 0 -0.767063" type="mesh" mesh="obstacle_2_0"/>
    <geom name="obstacle_2_1" class="obstacle" pos="-0.6409 4.7541 0" quat="0.641572 0 0 -0.767063" type="mesh" mesh="obstacle_2_1"/>
    <geom name="obstacle_3" class="obstacle" size="0.2484 0.1643 0.3" pos="4.0384 -2.5046 0.3" quat="0.992773 0 0 0.12001" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.3146 0.3" pos="-4.2266 -3.1484 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.5117 0.3604 0.3" pos="-3.8651 4.259 0.3" quat="0.0573149 0 0 0.998356" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.5226 0.3" pos="5.3931 -0.1559 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.5227 0.3" pos="2.2401 -5.838 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.2309 0.3" pos="-1.3073 -5.999 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.3742 0.1529 0.3" pos="0.6484 0.5979 0.3" quat="0.981251 0 0 -0.192736" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
