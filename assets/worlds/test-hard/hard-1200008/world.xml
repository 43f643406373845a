<mujoco model="hard-1200008">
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
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_6" content_type="model/stl" file="obstacle_6.stl"/>
    <mesh name="obstacle_8_0" content_type="model/stl" file="obstacle_8_0.stl"/>
    <mesh name="obstacle_8_1" content_type="model/stl" file="obstacle_8_1.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
    <mesh name="obstacle_31" content_type="model/stl" file="obstacle_31.stl"/>
    <mesh name="obstacle_33_0" content_type="model/stl" file="obstacle_33_0.stl"/>
    <mesh name="obstacle_33_1" content_type="model/stl" file="obstacle_33_1.stl"/>
    <mesh name="obstacle_37_0" content_type="model/stl" file="obstacle_37_0.stl"/>
    <mesh name="obstacle_37_1" content_type="model/stl" file="obstacle_37_1.stl"/>
    <mesh name="obstacle_38" content_type="model/stl" file="obstacle_38.stl"/>
    <mesh name="obstacle_39_0" content_type="model/stl" file="obstacle_39_0.stl"/>
    <mesh name="obstacle_39_1" content_type="model/stl" file="obstacle_39_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="3.8153 0.075 0.3" pos="-2.1154 3.4902 0.3" quat="0.939235 0 0 0.343274" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.5551 0.075 0.3" pos="-7.9972 -1.4725 0.3" quat="0.939235 0 0 0.343274" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.2017 0.075 0.3" pos="-3.3323 -0.1424 0.3" quat="0.933121 0 0 0.359563" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.8312 0.075 0.3" pos="-7.8491 -4.2304 0.3" quat="0.933121 0 0 0.359563" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.5998 0.3" pos="-6.8163 2.737 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" pos="2.9884 6.1099 0" quat="0.45266 0 0 0.891683" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" pos="-5.9421 -2.6949 0" quat="0.572209 0 0 -0.820108" type="mesh" mesh="obstacle_6"/>
    <geom name="obstacle_7" class="obstacle" size="0.4535 0.3074 0.3" pos="-3.7833 -3.1159 0.3" quat="0.967486 0 0 0.252923" type="box"/>
    <geom name="obstacle_8_0" class="obstacle" pos="0.5873 -4.6447 0" quat="0.588253 0 0 -0.808677" type="mesh" mesh="obstacle_8_0"/>
    <geom name="obstacle_8_1" class="obstacle" pos="0.5873 -4.6447 0" quat="0.588253 0 0 -0.808677" type="mesh" mesh="obstacle_8_1"/>
    <geom name="obstacle_9" class="obstacle" size="0.4228 0.3586 0.3" pos="2.262 -0.4002 0.3" quat="0.540302 0 0 -0.841471" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="0.5203 0.3" pos="3.1183 3.4951 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="1.1792 0.3" pos="-1.9835 -0.1324 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="1.0361 0.3" pos="3.6592 -4.7134 0.3" type="cylinder"/>
    <geom name="obstacle_13_0" class="obstacle" pos="-6.7161 -3.3738 0" quat="0.999921 0 0 -0.0125997" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="-6.7161 -3.3738 0" quat="0.999921 0 0 -0.0125997" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_14" class="obstacle" size="0.3866 0.3" pos="-4.0499 -2.9318 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.7741 0.3" pos="-5.4567 0.6697 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.3145 0.3" pos="6.5585 -1.0708 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.4944 0.4782 0.3" pos="0.2839 4.8773 0.3" quat="0.95702 0 0 0.290022" type="box"/>
    <geom name="obstacle_18_0" class="obstacle" pos="4.3901 -7.2285 0" quat="0.248127 0 0 -0.968728" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="4.3901 -7.2285 0" quat="0.248127 0 0 -0.968728" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_19" class="obstacle" size="0.7193 0.5905 0.3" pos="-4.6441 4.73 0.3" quat="0.647726 0 0 0.761873" type="box"/>
    <geom name="obstacle_20" class="obstacle" pos="-6.8747 0.1775 0" quat="0.870932 0 0 -0.491403" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" size="0.3483 0.287 0.3" pos="-3.6521 -3.2089 0.3" quat="0.49401 0 0 0.869456" type="box"/>
    <geom name="obstacle_22" class="obstacle" size="0.337 0.3" pos="5.1584 0.573 0.3" type="cylinder"/>
    <geom name="obstacle_23" class="obstacle" size="0.3634 0.3" pos="4.7541 0.7595 0.3" type="cylinder"/>
    <geom name="obstacle_24" class="obstacle" size="0.7129 0.5873 0.3" pos="-4.4048 4.2947 0.3" quat="0.822758 0 0 0.568392" type="box"/>
    <geom name="obstacle_25" class="obstacle" size="0.4539 0.4139 0.3" pos="2.9111 6.3234 0.3" quat="0.997079 0 0 0.0763756" type="box"/>
    <geom name="obstacle_26" class="obstacle" size="0.822 0.4642 0.3" pos="3.8085 6.3417 0.3" quat="0.61965 0 0 0.784878" type="box"/>
    <geom name="obstacle_27" class="obstacle" size="1.0689 0.3" pos="-3.4194 -3.6803 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" size="0.9668 0.3" pos="6.6869 5.0998 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.6394 0.3" pos="1.3814 1.9651 0.3" type="cylinder"/>
    <geom name="obstacle_30" class="obstacle" size="0.7168 0.3" pos="-0.0224 5.741 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" pos="2.9423 -5.5957 0" quat="0.982863 0 0 0.18434" type="mesh" mesh="obstacle_31"/>
    <geom name="obstacle_32" class="obstacle" size="0.7694 0.4088 0.3" pos="4.0437 -1.5277 0.3" quat="0.789287 0 0 0.614025" type="box"/>
    <geom name="obstacle_33_0" class="obstacle" pos="-3.7036 4.8837 0" quat="0.907795 0 0 0.419414" type="mesh" mesh="obstacle_33_0"/>
    <geom name="obstacle_33_1" class="obstacle" pos="-3.7036 4.8837 0" quat="0.907795 0 0 0.419414" type="mesh" mesh="obstacle_33_1"/>
    <geom name="obstacle_34" class="obstacle" size="0.2678 0.2609 0.3" pos="1.0217 -2.5131 0.3" quat="0.241728 0 0 0.970344" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="1.0469 0.6627 0.3" pos="-6.7487 -3.8079 0.3" quat="0.898525 0 0 0.438923" type="box"/>
    <geom name="obstacle_36" class="obstacle" size="0.6211 0.3" pos="6.6878 1.8888 0.3" type="cylinder"/>
    <geom name="obstacle_37_0" class="obstacle" pos="-7.113 -3.9753 0" quat="0.777069 0 0 -0.629415" type="mesh" mesh="obstacle_37_0"/>
    <geom name="obstacle_37_1" class="obstacle" pos="-7.113 -3.9753 0" quat="0.777069 0 0 -0.629415" type="mesh" mesh="obstacle_37_1"/>
    <geom name="obstacle_38" class="obstacle" pos="0.2192 -4.8973 0" quat="0.436942 0 0 0.89949" type="mesh" mesh="obstacle_38"/>
    <geom name="obstacle_39_0" class="obstacle" pos="7.2694 -3.2907 0" quat="0.899248 0 0 0.43744" type="mesh" mesh="obstacle_39_0"/>
    <geom name="obstacle_39_1" class="obstacle" pos="7.2694 -3.2907 0" quat="0.899248 0 0 0.43744" type="mesh" mesh="obstacle_39_1"/>
    <geom name="obstacle_40" class="obstacle" size="0.8764 0.3" pos="7.4928 -6.5701 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
