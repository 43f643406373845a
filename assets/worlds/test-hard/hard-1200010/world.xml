<mujoco model="hard-1200010">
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
    <mesh name="obstacle_12_0" content_type="model/stl" file="obstacle_12_0.stl"/>
    <mesh name="obstacle_12_1" content_type="model/stl" file="obstacle_12_1.stl"/>
    <mesh name="obstacle_12_2" content_type="model/stl" file="obstacle_12_2.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_28" content_type="model/stl" file="obstacle_28.stl"/>
    <mesh name="obstacle_29" content_type="model/stl" file="obstacle_29.stl"/>
    <mesh name="obstacle_33" content_type="model/stl" file="obstacle_33.stl"/>
    <mesh name="obstacle_38_0" content_type="model/stl" file="obstacle_38_0.stl"/>
    <mesh name="obstacle_38_1" content_type="model/stl" file="obstacle_38_1.stl"/>
    <mesh name="obstacle_42_0" content_type="model/stl" file="obstacle_42_0.stl"/>
    <mesh name="obstacle_42_1" content_type="model/stl" file="obstacle_42_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="4.2094 0.075 0.3" pos="2.46 0.6644 0.3" quat="0.992646 0 0 0.121052" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.0415 0.075 0.3" pos="-4.7777 -1.1272 0.3" quat="0.992646 0 0 0.121052" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.2788 0.075 0.3" pos="-3.3602 0.3761 0.3" quat="0.516318 0 0 -0.856397" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.2788 0.075 0.3" pos="-4.3913 0.9204 0.3" quat="0.516318 0 0 -0.856397" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="3.2487 0.075 0.3" pos="-1.8171 1.3004 0.3" quat="0.99878 0 0 0.0493799" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="1.9781 0.075 0.3" pos="-8.0221 0.6852 0.3" quat="0.99878 0 0 0.0493799" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="3.8667 0.075 0.3" pos="-3.986 8.3398 0.3" quat="0.999786 0 0 -0.0206985" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_7" class="obstacle" size="3.8667 0.075 0.3" pos="-4.0488 6.8245 0.3" quat="0.999786 0 0 -0.0206985" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_8" class="obstacle" size="1.0375 0.3607 0.3" pos="5.2844 7.4793 0.3" quat="0.99863 0 0 -0.0523261" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.378 0.1872 0.3" pos="-6.6574 -3.9997 0.3" quat="0.994929 0 0 -0.10058" type="box"/>
    <geom name="obstacle_10" class="obstacle" size="1.0704 0.574 0.3" pos="-5.9094 6.1368 0.3" quat="0.770959 0 0 0.636884" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="1.0656 0.5483 0.3" pos="1.6472 5.5897 0.3" quat="0.271447 0 0 -0.962453" type="box"/>
    <geom name="obstacle_12_0" class="obstacle" pos="4.5593 1.0778 0" quat="0.472034 0 0 -0.88158" type="mesh" mesh="obstacle_12_0"/>
    <geom name="obstacle_12_1" class="obstacle" pos="4.5593 1.0778 0" quat="0.472034 0 0 -0.88158" type="mesh" mesh="obstacle_12_1"/>
    <geom name="obstacle_12_2" class="obstacle" pos="4.5593 1.0778 0" quat="0.472034 0 0 -0.88158" type="mesh" mesh="obstacle_12_2"/>
    <geom name="obstacle_13" class="obstacle" size="0.9058 0.3" pos="-3.5411 1.3279 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" pos="-3.1464 1.6223 0" quat="0.997333 0 0 0.072985" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" pos="-2.9257 -5.1873 0" quat="0.428468 0 0 0.903557" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.4221 0.4107 0.3" pos="-7.0717 -3.5687 0.3" quat="0.289636 0 0 -0.957137" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.7943 0.3" pos="-7.5641 -6.4174 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" pos="-5.5797 4.5736 0" quat="0.937716 0 0 0.347403" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="0.6108 0.3" pos="-5.2065 -1.6588 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" pos="1.3446 -6.5396 0" quat="0.871325 0 0 0.490706" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" size="0.8726 0.3" pos="1.8173 5.5297 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="1.0758 0.3594 0.3" pos="-5.1725 -2.0449 0.3" quat="0.651907 0 0 -0.758299" type="box"/>
    <geom name="obstacle_23" class="obstacle" pos="-3.487 1.2408 0" quat="0.0602099 0 0 0.998186" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24" class="obstacle" size="0.4576 0.3" pos="7.115 -6.1639 0.3" type="cylinder"/>
    <geom name="obstacle_25" class="obstacle" size="0.6836 0.3" pos="-2.3464 6.3874 0.3" type="cylinder"/>
    <geom name="obstacle_26" class="obstacle" size="0.4557 0.1836 0.3" pos="-4.8294 3.764 0.3" quat="0.449804 0 0 -0.893127" type="box"/>
    <geom name="obstacle_27" class="obstacle" size="0.3458 0.3" pos="7.5879 -6.633 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" pos="1.9759 6.6132 0" quat="0.968053 0 0 -0.250745" type="mesh" mesh="obstacle_28"/>
    <geom name="obstacle_29" class="obstacle" pos="7.2866 1.9536 0" quat="0.970885 0 0 -0.239548" type="mesh" mesh="obstacle_29"/>
    <geom name="obstacle_30" class="obstacle" size="0.6927 0.6845 0.3" pos="7.0578 -3.123 0.3" quat="0.954922 0 0 -0.296857" type="box"/>
    <geom name="obstacle_31" class="obstacle" size="0.9285 0.712 0.3" pos="-5.3215 -1.9081 0.3" quat="0.935562 0 0 0.353163" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.415 0.3" pos="-2.4731 -2.4699 0.3" type="cylinder"/>
    <geom name="obstacle_33" class="obstacle" pos="2.396 5.71 0" quat="0.609592 0 0 0.792715" type="mesh" mesh="obstacle_33"/>
    <geom name="obstacle_34" class="obstacle" size="0.5785 0.2117 0.3" pos="8.0906 7.5925 0.3" quat="0.992384 0 0 0.123186" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="0.6232 0.5519 0.3" pos="-0.1732 -2.4971 0.3" quat="0.314373 0 0 -0.949299" type="box"/>
    <geom name="obstacle_36" class="obstacle" size="1.0672 0.61 0.3" pos="6.0431 -3.1037 0.3" quat="0.92073 0 0 0.390201" type="box"/>
    <geom name="obstacle_37" class="obstacle" size="0.5902 0.3" pos="5.6272 -3.5299 0.3" type="cylinder"/>
    <geom name="obstacle_38_0" class="obstacle" pos="-3.1128 -8.3038 0" quat="0.544964 0 0 -0.838459" type="mesh" mesh="obstacle_38_0"/>
    <geom name="obstacle_38_1" class="obstacle" pos="-3.1128 -8.3038 0" quat="0.544964 0 0 -0.838459" type="mesh" mesh="obstacle_38_1"/>
    <geom name="obstacle_39" class="obstacle" size="0.7037 0.3427 0.3" pos="-1.9707 6.1263 0.3" quat="0.771501 0 0 -0.636229" type="box"/>
    <geom name="obstacle_40" class="obstacle" size="0.8477 0.2581 0.3" pos="-4.8945 -1.032 0.3" quat="0.98126 0 0 -0.192687" type="box"/>
    <geom name="obstacle_41" class="obstacle" size="0.4969 0.3" pos="5.792 7.436 0.3" type="cylinder"/>
    <geom name="obstacle_42_0" class="obstacle" pos="-7.6294 -6.1835 0" quat="0.709611 0 0 0.704593" type="mesh" mesh="obstacle_42_0"/>
    <geom name="obstacle_42_1" class="obstacle" pos="-7.6294 -6.1835 0" quat="0.709611 0 0 0.704593" type="mesh" mesh="obstacle_42_1"/>
    <geom name="obstacle_43" class="obstacle" size="0.2611 0.3" pos="-4.5677 8.5239 0.3" type="cylinder"/>
    <geom name="obstacle_44" class="obstacle" size="0.3857 0.3" pos="2.3857 -6.3275 0.3" type="cylinder"/>
    <geom name="obstacle_45" class="obstacle" size="0.5755 0.3" pos="2.2562 -2.1453 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
