<mujoco model="easy-1000018">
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
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_4_2" content_type="model/stl" file="obstacle_4_2.stl"/>
    <mesh name="obstacle_5_0" content_type="model/stl" file="obstacle_5_0.stl"/>
    <mesh name="obstacle_5_1" content_type="model/stl" file="obstacle_5_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="8.15 8.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="8.15 0.075 0.3" pos="0 -8.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 8.15 0.3" pos="8.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="8.15 0.075 0.3" pos="0 8.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 8.15 0.3" pos="-8.075 0 0.3"/>
    <geom name="obstacle_0_0" class="obstacle" pos="-1.5833 0.4508 0" quat="0.978908 0 0 -0.204301" type="mesh" mesh="obstacle_0_0"/>
    <geom name="obstacle_0_1" class="obstacle" pos="-1.5833 0.4508 0" quat="0.978908 0 0 -0.204301" type="mesh" mesh="obstacle_0_1"/>
    <geom name="obstacle_1" class="obstacle" size="0.472 0.4635 0.3" pos="-0.2187 -5.4148 0.3" quat="0.0268931 0 0 0.999638" type="box"/>
    <geom name="obstacle_2" class="obstacle" size="0.3602 0.3" pos="3.94 2.7557 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.257 0.2292 0.3" pos="6.0194 -3.4921 0.3" quat="0.860192 0 0 0.50997" type="box"/>
    <geom name="obstacle_4_0" class="obstacle" pos="-2.3603 3.7386 0" quat="0.604467 0 0 0.79663" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="-2.3603 3.7386 0" quat="0.604467 0 0 0.79663" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_4_2" class="obstacle" pos="-2.3603 3.7386 0" quat="0.604467 0 0 0.79663" type="mesh" mesh="obstacle_4_2"/>
    <geom name="obstacle_5_0" class="obstacle" pos="0.7735 -2.7653 0" quat="0.779581 0 0 0.626302" type="mesh" mesh="obstacle_5_0"/>
    <geom name="obstacle_5_1" class="obstacle" pos="0.7735 -2.7653 0" quat="0.779581 0 0 0.626302" type="mesh" mesh="obstacle_5_1"/>
    <geom name="obstacle_6" class="obstacle" size="0.2505 0.1107 0.3" pos="1.8367 1.8536 0.3" quat="0.559429 0 0 -0.828879" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.234 0.3" pos="-6.0853 -3.4067 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.3013 0.3" pos="-3.4167 -1.6601 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.3626 0.1183 0.3" pos="1.6055 1.517 0.3" quat="0.787533 0 0 0.616272" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
