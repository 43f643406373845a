<mujoco model="hard-1200013">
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
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_7_2" content_type="model/stl" file="obstacle_7_2.stl"/>
    <mesh name="obstacle_9" content_type="model/stl" file="obstacle_9.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_13_2" content_type="model/stl" file="obstacle_13_2.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_15_2" content_type="model/stl" file="obstacle_15_2.stl"/>
    <mesh name="obstacle_16" content_type="model/stl" file="obstacle_16.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_19" content_type="model/stl" file="obstacle_19.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_20_2" content_type="model/stl" file="obstacle_20_2.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_24" content_type="model/stl" file="obstacle_24.stl"/>
    <mesh name="obstacle_26_0" content_type="model/stl" file="obstacle_26_0.stl"/>
    <mesh name="obstacle_26_1" content_type="model/stl" file="obstacle_26_1.stl"/>
    <mesh name="obstacle_26_2" content_type="model/stl" file="obstacle_26_2.stl"/>
    <mesh name="obstacle_29" content_type="model/stl" file="obstacle_29.stl"/>
    <mesh name="obstacle_31" content_type="model/stl" file="obstacle_31.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.1838 0.075 0.3" pos="3.5271 -0.2792 0.3" quat="0.974928 0 0 0.222521" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="3.5644 0.075 0.3" pos="-2.6552 -3.2562 0.3" quat="0.974928 0 0 0.222521" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.7625 0.075 0.3" pos="-5.3059 1.5992 0.3" quat="0.91221 0 0 0.409723" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.7625 0.075 0.3" pos="-4.4341 0.8245 0.3" quat="0.91221 0 0 0.409723" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.7595 0.3" pos="5.0006 3.3772 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.9156 0.727 0.3" pos="0.7429 -4.5958 0.3" quat="0.939988 0 0 -0.341206" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.7484 0.5067 0.3" pos="4.4388 -3.9222 0.3" quat="0.288487 0 0 -0.957484" type="box"/>
    <geom name="obstacle_7_0" class="obstacle" pos="-4.3728 1.451 0" quat="0.86116 0 0 -0.508335" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="-4.3728 1.451 0" quat="0.86116 0 0 -0.508335" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_7_2" class="obstacle" pos="-4.3728 1.451 0" quat="0.86116 0 0 -0.508335" type="mesh" mesh="obstacle_7_2"/>
    <geom name="obstacle_8" class="obstacle" size="0.9399 0.3" pos="-3.7357 2.8459 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" pos="1.0051 -3.3928 0" quat="0.398744 0 0 0.917062" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10" class="obstacle" size="0.4217 0.4144 0.3" pos="2.2072 -1.4563 0.3" quat="0.916682 0 0 0.399618" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.611 0.3" pos="-1.5809 0.7697 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.8242 0.5382 0.3" pos="-1.4311 0.3844 0.3" quat="0.880396 0 0 -0.474239" type="box"/>
    <geom name="obstacle_13_0" class="obstacle" pos="-2.1825 -2.7241 0" quat="0.914894 0 0 0.403693" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="-2.1825 -2.7241 0" quat="0.914894 0 0 0.403693" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_13_2" class="obstacle" pos="-2.1825 -2.7241 0" quat="0.914894 0 0 0.403693" type="mesh" mesh="obstacle_13_2"/>
    <geom name="obstacle_14" class="obstacle" size="1.1558 0.3" pos="-4.5222 1.04 0.3" type="cylinder"/>
    <geom name="obstacle_15_0" class="obstacle" pos="-0.171 3.2204 0" quat="0.13845 0 0 0.990369" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="-0.171 3.2204 0" quat="0.13845 0 0 0.990369" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_15_2" class="obstacle" pos="-0.171 3.2204 0" quat="0.13845 0 0 0.990369" type="mesh" mesh="obstacle_15_2"/>
    <geom name="obstacle_16" class="obstacle" pos="-6.4847 -8.3184 0" quat="0.211829 0 0 -0.977307" type="mesh" mesh="obstacle_16"/>
    <geom name="obstacle_17" class="obstacle" size="0.8007 0.7591 0.3" pos="-5.5084 -4.4501 0.3" quat="0.586067 0 0 0.810263" type="box"/>
    <geom name="obstacle_18" class="obstacle" pos="7.0889 0.0469 0" quat="0.900751 0 0 0.434335" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" pos="4.7736 -8.4843 0" quat="0.679878 0 0 -0.733325" type="mesh" mesh="obstacle_19"/>
    <geom name="obstacle_20_0" class="obstacle" pos="6.2834 8.6554 0" quat="0.740219 0 0 -0.672366" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="6.2834 8.6554 0" quat="0.740219 0 0 -0.672366" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_20_2" class="obstacle" pos="6.2834 8.6554 0" quat="0.740219 0 0 -0.672366" type="mesh" mesh="obstacle_20_2"/>
    <geom name="obstacle_21" class="obstacle" size="1.0578 0.9078 0.3" pos="4.3472 4.4993 0.3" quat="0.992827 0 0 -0.119563" type="box"/>
    <geom name="obstacle_22" class="obstacle" pos="6.6683 -7.1238 0" quat="0.454175 0 0 0.890912" type="mesh" mesh="obstacle_22"/>
    <geom name="obstacle_23" class="obstacle" pos="7.598 -0.0163 0" quat="0.578221 0 0 -0.81588" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24" class="obstacle" pos="-1.2719 -0.1014 0" quat="0.993475 0 0 0.114051" type="mesh" mesh="obstacle_24"/>
    <geom name="obstacle_25" class="obstacle" size="0.7817 0.4051 0.3" pos="-1.4481 -0.0934 0.3" quat="0.368873 0 0 0.92948" type="box"/>
    <geom name="obstacle_26_0" class="obstacle" pos="-1.6706 -0.0007 0" quat="0.533257 0 0 0.845953" type="mesh" mesh="obstacle_26_0"/>
    <geom name="obstacle_26_1" class="obstacle" pos="-1.6706 -0.0007 0" quat="0.533257 0 0 0.845953" type="mesh" mesh="obstacle_26_1"/>
    <geom name="obstacle_26_2" class="obstacle" pos="-1.6706 -0.0007 0" quat="0.533257 0 0 0.845953" type="mesh" mesh="obstacle_26_2"/>
    <geom name="obstacle_27" class="obstacle" size="0.5533 0.3" pos="-1.3578 -3.1906 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" size="0.5438 0.3" pos="0.3263 3.0649 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" pos="6.9417 -5.0735 0" quat="0.396863 0 0 0.917878" type="mesh" mesh="obstacle_29"/>
    <geom name="obstacle_30" class="obstacle" size="0.3473 0.2987 0.3" pos="-4.3811 0.2132 0.3" quat="0.260892 0 0 0.965368" type="box"/>
    <geom name="obstacle_31" class="obstacle" pos="-1.0773 0.4959 0" quat="0.981028 0 0 0.193865" type="mesh" mesh="obstacle_31"/>
    <geom name="obstacle_32" class="obstacle" size="0.5759 0.1956 0.3" pos="2.3124 1.7642 0.3" quat="0.979416 0 0 -0.201853" type="box"/>
    <geom name="obstacle_33" class="obstacle" size="0.6234 0.3" pos="-1.0325 -0.3021 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
