<mujoco model="hard-1200018">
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
    <mesh name="obstacle_8_0" content_type="model/stl" file="obstacle_8_0.stl"/>
    <mesh name="obstacle_8_1" content_type="model/stl" file="obstacle_8_1.stl"/>
    <mesh name="obstacle_12_0" content_type="model/stl" file="obstacle_12_0.stl"/>
    <mesh name="obstacle_12_1" content_type="model/stl" file="obstacle_12_1.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_24" content_type="model/stl" file="obstacle_24.stl"/>
    <mesh name="obstacle_26_0" content_type="model/stl" file="obstacle_26_0.stl"/>
    <mesh name="obstacle_26_1" content_type="model/stl" file="obstacle_26_1.stl"/>
    <mesh name="obstacle_31" content_type="model/stl" file="obstacle_31.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="4.2194 0.075 0.3" pos="-0.5984 2.6135 0.3" quat="0.875053 0 0 0.484026" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="4.2194 0.075 0.3" pos="0.6514 1.8295 0.3" quat="0.875053 0 0 0.484026" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.8577 0.075 0.3" pos="-2.2445 -5.9578 0.3" quat="0.746107 0 0 -0.665826" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.8577 0.075 0.3" pos="-3.5357 -6.105 0.3" quat="0.746107 0 0 -0.665826" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="3.4514 0.075 0.3" pos="2.3538 -2.5735 0.3" quat="0.736679 0 0 -0.676242" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="2.2464 0.075 0.3" pos="1.7437 4.5466 0.3" quat="0.736679 0 0 -0.676242" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="0.7187 0.5846 0.3" pos="-0.7707 0.9804 0.3" quat="0.82652 0 0 0.562908" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.5139 0.3" pos="-7.3672 1.9097 0.3" type="cylinder"/>
    <geom name="obstacle_8_0" class="obstacle" pos="-2.6874 2.5067 0" quat="0.780457 0 0 -0.62521" type="mesh" mesh="obstacle_8_0"/>
    <geom name="obstacle_8_1" class="obstacle" pos="-2.6874 2.5067 0" quat="0.780457 0 0 -0.62521" type="mesh" mesh="obstacle_8_1"/>
    <geom name="obstacle_9" class="obstacle" size="0.4432 0.2237 0.3" pos="-6.1175 5.626 0.3" quat="0.420591 0 0 0.90725" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.2625 0.3" pos="-4.4483 7.0432 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.4757 0.3" pos="7.6386 0.6895 0.3" type="cylinder"/>
    <geom name="obstacle_12_0" class="obstacle" pos="2.3252 -1.9381 0" quat="0.993835 0 0 -0.110872" type="mesh" mesh="obstacle_12_0"/>
    <geom name="obstacle_12_1" class="obstacle" pos="2.3252 -1.9381 0" quat="0.993835 0 0 -0.110872" type="mesh" mesh="obstacle_12_1"/>
    <geom name="obstacle_13" class="obstacle" size="1.051 0.4149 0.3" pos="-5.2703 7.6638 0.3" quat="0.982371 0 0 -0.186944" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="1.032 0.3" pos="-0.55 1.4212 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.2964 0.3" pos="6.6278 8.1018 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.3628 0.2129 0.3" pos="5.0645 2.4711 0.3" quat="0.760931 0 0 -0.648833" type="box"/>
    <geom name="obstacle_17" class="obstacle" pos="-5.2732 0.6959 0" quat="0.993349 0 0 0.115144" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18" class="obstacle" size="0.7656 0.3" pos="7.5507 0.4902 0.3" type="cylinder"/>
    <geom name="obstacle_19" class="obstacle" size="0.878 0.3" pos="-2.0247 4.6092 0.3" type="cylinder"/>
    <geom name="obstacle_20_0" class="obstacle" pos="4.6946 -8.3077 0" quat="0.600276 0 0 -0.799793" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="4.6946 -8.3077 0" quat="0.600276 0 0 -0.799793" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_21" class="obstacle" pos="2.9111 -0.2664 0" quat="0.182468 0 0 -0.983212" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" size="0.7685 0.3" pos="2.4645 3.5731 0.3" type="cylinder"/>
    <geom name="obstacle_23" class="obstacle" size="0.3495 0.3" pos="-7.6311 -2.438 0.3" type="cylinder"/>
    <geom name="obstacle_24" class="obstacle" pos="0.8242 -8.2468 0" quat="0.0166456 0 0 -0.999861" type="mesh" mesh="obstacle_24"/>
    <geom name="obstacle_25" class="obstacle" size="1.2386 0.4491 0.3" pos="-1.1668 6.2521 0.3" quat="0.732983 0 0 0.680247" type="box"/>
    <geom name="obstacle_26_0" class="obstacle" pos="2.3147 -3.4327 0" quat="0.971159 0 0 0.238431" type="mesh" mesh="obstacle_26_0"/>
    <geom name="obstacle_26_1" class="obstacle" pos="2.3147 -3.4327 0" quat="0.971159 0 0 0.238431" type="mesh" mesh="obstacle_26_1"/>
    <geom name="obstacle_27" class="obstacle" size="0.7466 0.3" pos="-5.9051 -5.5717 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" size="0.9108 0.3" pos="4.9606 -5.7366 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.8508 0.2741 0.3" pos="-8.0327 8.0487 0.3" quat="0.762227 0 0 -0.64731" type="box"/>
    <geom name="obstacle_30" class="obstacle" size="1.1235 0.3" pos="2.2968 -3.7236 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" pos="-2.0429 5.6476 0" quat="0.631042 0 0 0.775748" type="mesh" mesh="obstacle_31"/>
    <geom name="obstacle_32" class="obstacle" size="0.8782 0.3" pos="7.3608 1.9436 0.3" type="cylinder"/>
    <geom name="obstacle_33" class="obstacle" size="0.7818 0.3" pos="-5.6729 -8.177 0.3" type="cylinder"/>
    <geom name="obstacle_34" class="obstacle" size="0.7212 0.3" pos="-1.8434 4.7443 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
