<mujoco model="hard-1200001">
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
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_8" content_type="model/stl" file="obstacle_8.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_13_2" content_type="model/stl" file="obstacle_13_2.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_15_2" content_type="model/stl" file="obstacle_15_2.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_16_2" content_type="model/stl" file="obstacle_16_2.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_25" content_type="model/stl" file="obstacle_25.stl"/>
    <mesh name="obstacle_27" content_type="model/stl" file="obstacle_27.stl"/>
    <mesh name="obstacle_30" content_type="model/stl" file="obstacle_30.stl"/>
    <mesh name="obstacle_32" content_type="model/stl" file="obstacle_32.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.7248 0.075 0.3" pos="5.7625 -3.4979 0.3" quat="0.963437 0 0 -0.267936" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.106 0.075 0.3" pos="0.5651 -0.3646 0.3" quat="0.963437 0 0 -0.267936" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="4.4264 0.075 0.3" pos="2.6105 0.0015 0.3" quat="0.609156 0 0 -0.79305" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="4.4264 0.075 0.3" pos="1.2618 0.3614 0.3" quat="0.609156 0 0 -0.79305" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4_0" class="obstacle" pos="6.4298 -5.7297 0" quat="0.4556 0 0 -0.890185" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="6.4298 -5.7297 0" quat="0.4556 0 0 -0.890185" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.6736 0.6426 0.3" pos="-1.5968 6.2304 0.3" quat="0.349555 0 0 0.936916" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.5279 0.3" pos="-5.8362 0.8196 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.9116 0.3" pos="4.1014 -6.7687 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" pos="7.4286 0.7485 0" quat="0.402363 0 0 0.91548" type="mesh" mesh="obstacle_8"/>
    <geom name="obstacle_9" class="obstacle" size="0.4161 0.3" pos="4.8771 2.3069 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="1.1377 0.3" pos="-3.8747 -3.3951 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="1.1166 0.5785 0.3" pos="1.4542 -0.0491 0.3" quat="0.303102 0 0 0.952958" type="box"/>
    <geom name="obstacle_12" class="obstacle" pos="7.0357 7.5139 0" quat="0.143549 0 0 0.989643" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13_0" class="obstacle" pos="5.1571 2.4774 0" quat="0.995386 0 0 -0.0959522" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="5.1571 2.4774 0" quat="0.995386 0 0 -0.0959522" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_13_2" class="obstacle" pos="5.1571 2.4774 0" quat="0.995386 0 0 -0.0959522" type="mesh" mesh="obstacle_13_2"/>
    <geom name="obstacle_14" class="obstacle" size="1.0221 0.5132 0.3" pos="0.8111 -3.6669 0.3" quat="0.999938 0 0 0.0110998" type="box"/>
    <geom name="obstacle_15_0" class="obstacle" pos="8.4636 3.0581 0" quat="0.283312 0 0 -0.959028" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="8.4636 3.0581 0" quat="0.283312 0 0 -0.959028" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_15_2" class="obstacle" pos="8.4636 3.0581 0" quat="0.283312 0 0 -0.959028" type="mesh" mesh="obstacle_15_2"/>
    <geom name="obstacle_16_0" class="obstacle" pos="-3.6747 1.7742 0" quat="0.861312 0 0 -0.508076" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="-3.6747 1.7742 0" quat="0.861312 0 0 -0.508076" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_16_2" class="obstacle" pos="-3.6747 1.7742 0" quat="0.861312 0 0 -0.508076" type="mesh" mesh="obstacle_16_2"/>
    <geom name="obstacle_17" class="obstacle" size="0.4707 0.3" pos="-1.2107 -7.577 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="0.428 0.3" pos="8.4674 -6.919 0.3" type="cylinder"/>
    <geom name="obstacle_19" class="obstacle" size="1.0322 0.4201 0.3" pos="4.0585 2.3793 0.3" quat="0.511686 0 0 0.859172" type="box"/>
    <geom name="obstacle_20" class="obstacle" size="0.9869 0.9241 0.3" pos="-6.6144 -5.6734 0.3" quat="0.87012 0 0 -0.492839" type="box"/>
    <geom name="obstacle_21" class="obstacle" pos="2.0048 -3.435 0" quat="0.999872 0 0 0.0159993" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" size="0.3161 0.3" pos="2.0523 -3.3396 0.3" type="cylinder"/>
    <geom name="obstacle_23" class="obstacle" size="0.9554 0.3" pos="-5.3647 5.5648 0.3" type="cylinder"/>
    <geom name="obstacle_24" class="obstacle" size="1.0833 0.7172 0.3" pos="1.4551 -0.6465 0.3" quat="0.9947 0 0 -0.102818" type="box"/>
    <geom name="obstacle_25" class="obstacle" pos="8.2375 -4.4036 0" quat="0.517174 0 0 0.85588" type="mesh" mesh="obstacle_25"/>
    <geom name="obstacle_26" class="obstacle" size="0.2881 0.3" pos="5.3798 4.6677 0.3" type="cylinder"/>
    <geom name="obstacle_27" class="obstacle" pos="0.7235 0.3061 0" quat="0.998004 0 0 0.0631579" type="mesh" mesh="obstacle_27"/>
    <geom name="obstacle_28" class="obstacle" size="0.8683 0.3" pos="0.0159 -0.7571 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.5335 0.3" pos="1.8248 4.0074 0.3" type="cylinder"/>
    <geom name="obstacle_30" class="obstacle" pos="-4.8617 7.342 0" quat="0.963168 0 0 -0.268899" type="mesh" mesh="obstacle_30"/>
    <geom name="obstacle_31" class="obstacle" size="0.6563 0.4208 0.3" pos="-7.2873 -4.7834 0.3" quat="0.54777 0 0 0.836629" type="box"/>
    <geom name="obstacle_32" class="obstacle" pos="1.7169 8.4072 0" quat="0.614574 0 0 -0.788859" type="mesh" mesh="obstacle_32"/>
    <geom name="obstacle_33" class="obstacle" size="0.6046 0.3" pos="-7.8235 4.0453 0.3" type="cylinder"/>
    <geom name="obstacle_34" class="obstacle" size="0.6535 0.3" pos="-6.8036 -1.6278 0.3" type="cylinder"/>
    <geom name="obstacle_35" class="obstacle" size="0.3562 0.3" pos="0.7906 -7.0387 0.3" type="cylinder"/>
    <geom name="obstacle_36" class="obstacle" size="0.3976 0.2412 0.3" pos="0.7818 -0.0897 0.3" quat="0.321295 0 0 -0.946979" type="box"/>
    <geom name="obstacle_37" class="obstacle" size="0.4473 0.3" pos="7.8764 -4.323 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
