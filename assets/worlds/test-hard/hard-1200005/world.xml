<mujoco model="hard-1200005">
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
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_10_2" content_type="model/stl" file="obstacle_10_2.stl"/>
    <mesh name="obstacle_10_3" content_type="model/stl" file="obstacle_10_3.stl"/>
    <mesh name="obstacle_11_0" content_type="model/stl" file="obstacle_11_0.stl"/>
    <mesh name="obstacle_11_1" content_type="model/stl" file="obstacle_11_1.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_17_0" content_type="model/stl" file="obstacle_17_0.stl"/>
    <mesh name="obstacle_17_1" content_type="model/stl" file="obstacle_17_1.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_29" content_type="model/stl" file="obstacle_29.stl"/>
    <mesh name="obstacle_36" content_type="model/stl" file="obstacle_36.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="1.367 0.075 0.3" pos="-0.7798 -8.6563 0.3" quat="0.791247 0 0 -0.611496" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.0277 0.075 0.3" pos="-1.9556 -4.1441 0.3" quat="0.791247 0 0 -0.611496" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.6063 0.075 0.3" pos="4.1853 -7.225 0.3" quat="0.909735 0 0 -0.415189" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.3436 0.075 0.3" pos="-1.3065 -0.893 0.3" quat="0.909735 0 0 -0.415189" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="1.1773 0.075 0.3" pos="1.4585 -8.8286 0.3" quat="0.772708 0 0 -0.634762" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="2.9658 0.075 0.3" pos="0.3754 -3.3577 0.3" quat="0.772708 0 0 -0.634762" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="0.5602 0.3" pos="-4.9674 -5.1273 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.8202 0.3" pos="-5.4015 -6.3943 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="1.1064 0.668 0.3" pos="-1.0956 0.3649 0.3" quat="0.983763 0 0 -0.179472" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.7386 0.3948 0.3" pos="2.4509 3.462 0.3" quat="0.994695 0 0 -0.102868" type="box"/>
    <geom name="obstacle_10_0" class="obstacle" pos="-0.9741 8.0945 0" quat="0.481483 0 0 0.876455" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="-0.9741 8.0945 0" quat="0.481483 0 0 0.876455" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_10_2" class="obstacle" pos="-0.9741 8.0945 0" quat="0.481483 0 0 0.876455" type="mesh" mesh="obstacle_10_2"/>
    <geom name="obstacle_10_3" class="obstacle" pos="-0.9741 8.0945 0" quat="0.481483 0 0 0.876455" type="mesh" mesh="obstacle_10_3"/>
    <geom name="obstacle_11_0" class="obstacle" pos="-0.0676 6.0066 0" quat="0.888376 0 0 -0.459116" type="mesh" mesh="obstacle_11_0"/>
    <geom name="obstacle_11_1" class="obstacle" pos="-0.0676 6.0066 0" quat="0.888376 0 0 -0.459116" type="mesh" mesh="obstacle_11_1"/>
    <geom name="obstacle_12" class="obstacle" size="0.5159 0.4334 0.3" pos="3.4414 -5.5892 0.3" quat="0.294705 0 0 -0.955588" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.4362 0.3" pos="-3.5856 6.4365 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="0.9623 0.6517 0.3" pos="-2.0619 -5.3316 0.3" quat="0.41564 0 0 0.909529" type="box"/>
    <geom name="obstacle_15" class="obstacle" pos="7.9919 -6.2608 0" quat="0.0893271 0 0 0.996002" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.8048 0.3" pos="0.2523 -3.3518 0.3" type="cylinder"/>
    <geom name="obstacle_17_0" class="obstacle" pos="5.6421 -3.6452 0" quat="0.400898 0 0 0.916123" type="mesh" mesh="obstacle_17_0"/>
    <geom name="obstacle_17_1" class="obstacle" pos="5.6421 -3.6452 0" quat="0.400898 0 0 0.916123" type="mesh" mesh="obstacle_17_1"/>
    <geom name="obstacle_18" class="obstacle" pos="-1.2418 4.3302 0" quat="0.752102 0 0 -0.659046" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="0.6973 0.3" pos="5.6387 -8.2624 0.3" type="cylinder"/>
    <geom name="obstacle_20_0" class="obstacle" pos="-7.1633 4.0014 0" quat="0.99984 0 0 0.017899" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="-7.1633 4.0014 0" quat="0.99984 0 0 0.017899" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_21" class="obstacle" size="0.5452 0.3" pos="-0.6499 -7.7282 0.3" type="cylinder"/>
    <geom name="obstacle_22" class="obstacle" size="0.4956 0.2042 0.3" pos="-5.2928 -7.1717 0.3" quat="0.0160456 0 0 0.999871" type="box"/>
    <geom name="obstacle_23" class="obstacle" size="0.8516 0.5303 0.3" pos="3.2944 6.7528 0.3" quat="0.818185 0 0 0.574956" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="1.0505 0.868 0.3" pos="6.0866 7.3575 0.3" quat="0.7722 0 0 0.63538" type="box"/>
    <geom name="obstacle_25" class="obstacle" size="0.5136 0.4834 0.3" pos="-6.9637 -2.873 0.3" quat="0.168834 0 0 0.985645" type="box"/>
    <geom name="obstacle_26" class="obstacle" size="0.3209 0.1797 0.3" pos="-2.7307 -8.2399 0.3" quat="0.908381 0 0 -0.418143" type="box"/>
    <geom name="obstacle_27" class="obstacle" size="0.6508 0.4292 0.3" pos="2.4165 -1.0186 0.3" quat="0.971088 0 0 -0.238722" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="0.3325 0.1903 0.3" pos="8.2288 -7.2492 0.3" quat="0.995734 0 0 -0.0922686" type="box"/>
    <geom name="obstacle_29" class="obstacle" pos="3.4759 0.9269 0" quat="0.412955 0 0 0.910751" type="mesh" mesh="obstacle_29"/>
    <geom name="obstacle_30" class="obstacle" size="0.2297 0.3" pos="-3.7693 -1.2333 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" size="0.4305 0.2461 0.3" pos="-7.1103 1.5632 0.3" quat="0.429281 0 0 0.903171" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.3821 0.3" pos="-5.3089 2.0185 0.3" type="cylinder"/>
    <geom name="obstacle_33" class="obstacle" size="0.5761 0.2167 0.3" pos="-2.8125 6.04 0.3" quat="0.988719 0 0 -0.149784" type="box"/>
    <geom name="obstacle_34" class="obstacle" size="0.99 0.5247 0.3" pos="2.5265 3.7904 0.3" quat="0.136172 0 0 0.990685" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="0.6454 0.3" pos="3.1861 8.0902 0.3" type="cylinder"/>
    <geom name="obstacle_36" class="obstacle" pos="5.8673 6.2207 0" quat="0.104306 0 0 -0.994545" type="mesh" mesh="obstacle_36"/>
    <geom name="obstacle_37" class="obstacle" size="0.6375 0.3" pos="6.5098 -5.8126 0.3" type="cylinder"/>
    <geom name="obstacle_38" class="obstacle" size="0.9501 0.5681 0.3" pos="-6.9382 -1.6535 0.3" quat="0.731859 0 0 -0.681456" type="box"/>
    <geom name="obstacle_39" class="obstacle" size="0.5948 0.3" pos="4.8977 -8.3922 0.3" type="cylinder"/>
    <geom name="obstacle_40" class="obstacle" size="0.8435 0.4176 0.3" pos="7.0045 6.4098 0.3" quat="0.450519 0 0 -0.892767" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
