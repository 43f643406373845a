<mujoco model="hard-1200016">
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
    <mesh name="obstacle_6" content_type="model/stl" file="obstacle_6.stl"/>
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_21_0" content_type="model/stl" file="obstacle_21_0.stl"/>
    <mesh name="obstacle_21_1" content_type="model/stl" file="obstacle_21_1.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_24_0" content_type="model/stl" file="obstacle_24_0.stl"/>
    <mesh name="obstacle_24_1" content_type="model/stl" file="obstacle_24_1.stl"/>
    <mesh name="obstacle_28" content_type="model/stl" file="obstacle_28.stl"/>
    <mesh name="obstacle_29_0" content_type="model/stl" file="obstacle_29_0.stl"/>
    <mesh name="obstacle_29_1" content_type="model/stl" file="obstacle_29_1.stl"/>
    <mesh name="obstacle_30" content_type="model/stl" file="obstacle_30.stl"/>
    <mesh name="obstacle_34_0" content_type="model/stl" file="obstacle_34_0.stl"/>
    <mesh name="obstacle_34_1" content_type="model/stl" file="obstacle_34_1.stl"/>
    <mesh name="obstacle_36" content_type="model/stl" file="obstacle_36.stl"/>
    <mesh name="obstacle_38" content_type="model/stl" file="obstacle_38.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="3.4355 0.075 0.3" pos="0.8114 -1.3106 0.3" quat="0.286284 0 0 -0.958145" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="3.4355 0.075 0.3" pos="0.0706 -0.1815 0.3" quat="0.286284 0 0 -0.958145" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.9832 0.075 0.3" pos="3.7641 -1.8741 0.3" quat="0.92428 0 0 -0.381714" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.524 0.075 0.3" pos="-1.6625 3.5297 0.3" quat="0.92428 0 0 -0.381714" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.5176 0.3" pos="-1.3342 -5.3288 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.902 0.3" pos="7.8527 -8.0528 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" pos="-3.7908 -5.1689 0" quat="0.354235 0 0 -0.935156" type="mesh" mesh="obstacle_6"/>
    <geom name="obstacle_7" class="obstacle" size="0.9066 0.7697 0.3" pos="1.6343 4.4468 0.3" quat="0.927417 0 0 -0.374029" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.8472 0.3" pos="-7.1701 -3.8845 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="1.1525 0.374 0.3" pos="-3.5539 1.435 0.3" quat="0.817523 0 0 0.575896" type="box"/>
    <geom name="obstacle_10_0" class="obstacle" pos="-6.5948 -3.8814 0" quat="0.992278 0 0 -0.12403" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="-6.5948 -3.8814 0" quat="0.992278 0 0 -0.12403" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_11" class="obstacle" pos="1.5967 4.2593 0" quat="0.056017 0 0 0.99843" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12" class="obstacle" size="0.773 0.5502 0.3" pos="2.4469 3.6727 0.3" quat="0.688701 0 0 -0.725045" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.5461 0.391 0.3" pos="1.442 4.2981 0.3" quat="0.312616 0 0 0.949879" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.6332 0.2291 0.3" pos="0.6276 7.3526 0.3" quat="0.182124 0 0 -0.983276" type="box"/>
    <geom name="obstacle_15" class="obstacle" size="0.7558 0.3" pos="-2.7768 -2.803 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.4843 0.3" pos="5.3274 3.1092 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.4757 0.3" pos="0.9727 -1.797 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" pos="-5.7071 6.2431 0" quat="0.159907 0 0 0.987132" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="0.3341 0.3075 0.3" pos="-3.1045 8.3689 0.3" quat="0.43307 0 0 -0.90136" type="box"/>
    <geom name="obstacle_20" class="obstacle" size="0.3903 0.3" pos="5.9206 5.2855 0.3" type="cylinder"/>
    <geom name="obstacle_21_0" class="obstacle" pos="-5.6391 1.8353 0" quat="0.335368 0 0 -0.942087" type="mesh" mesh="obstacle_21_0"/>
    <geom name="obstacle_21_1" class="obstacle" pos="-5.6391 1.8353 0" quat="0.335368 0 0 -0.942087" type="mesh" mesh="obstacle_21_1"/>
    <geom name="obstacle_22" class="obstacle" size="0.6415 0.441 0.3" pos="2.0143 4.589 0.3" quat="0.665636 0 0 -0.746276" type="box"/>
    <geom name="obstacle_23" class="obstacle" pos="-4.7287 -5.0793 0" quat="0.900795 0 0 0.434245" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24_0" class="obstacle" pos="7.9369 1.7696 0" quat="0.710456 0 0 0.703741" type="mesh" mesh="obstacle_24_0"/>
    <geom name="obstacle_24_1" class="obstacle" pos="7.9369 1.7696 0" quat="0.710456 0 0 0.703741" type="mesh" mesh="obstacle_24_1"/>
    <geom name="obstacle_25" class="obstacle" size="0.2797 0.3" pos="-5.4348 3.6972 0.3" type="cylinder"/>
    <geom name="obstacle_26" class="obstacle" size="0.2499 0.3" pos="-1.0262 -0.7259 0.3" type="cylinder"/>
    <geom name="obstacle_27" class="obstacle" size="1.0754 0.5872 0.3" pos="-7.7178 0.4054 0.3" quat="0.764004 0 0 -0.645211" type="box"/>
    <geom name="obstacle_28" class="obstacle" pos="-1.0427 -6.1243 0" quat="0.764456 0 0 0.644676" type="mesh" mesh="obstacle_28"/>
    <geom name="obstacle_29_0" class="obstacle" pos="8.0054 -2.0924 0" quat="0.999891 0 0 -0.0147495" type="mesh" mesh="obstacle_29_0"/>
    <geom name="obstacle_29_1" class="obstacle" pos="8.0054 -2.0924 0" quat="0.999891 0 0 -0.0147495" type="mesh" mesh="obstacle_29_1"/>
    <geom name="obstacle_30" class="obstacle" pos="1.8371 4.4079 0" quat="0.0276428 0 0 -0.999618" type="mesh" mesh="obstacle_30"/>
    <geom name="obstacle_31" class="obstacle" size="0.3219 0.3" pos="-5.2336 5.391 0.3" type="cylinder"/>
    <geom name="obstacle_32" class="obstacle" size="0.6239 0.3" pos="-2.7312 4.8679 0.3" type="cylinder"/>
    <geom name="obstacle_33" class="obstacle" size="0.4628 0.2358 0.3" pos="-8.3052 4.5918 0.3" quat="0.964157 0 0 0.265334" type="box"/>
    <geom name="obstacle_34_0" class="obstacle" pos="-4.6231 -4.7445 0" quat="0.853646 0 0 -0.520853" type="mesh" mesh="obstacle_34_0"/>
    <geom name="obstacle_34_1" class="obstacle" pos="-4.6231 -4.7445 0" quat="0.853646 0 0 -0.520853" type="mesh" mesh="obstacle_34_1"/>
    <geom name="obstacle_35" class="obstacle" size="0.3053 0.3" pos="-3.2773 -7.0739 0.3" type="cylinder"/>
    <geom name="obstacle_36" class="obstacle" pos="-7.0683 -4.0392 0" quat="0.99862 0 0 -0.0525258" type="mesh" mesh="obstacle_36"/>
    <geom name="obstacle_37" class="obstacle" size="0.5367 0.3" pos="2.1842 4.1847 0.3" type="cylinder"/>
    <geom name="obstacle_38" class="obstacle" pos="-2.9705 1.2283 0" quat="0.924414 0 0 -0.38139" type="mesh" mesh="obstacle_38"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
