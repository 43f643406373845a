<mujoco model="hard-1200019">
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
    <mesh name="obstacle_9" content_type="model/stl" file="obstacle_9.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
    <mesh name="obstacle_26" content_type="model/stl" file="obstacle_26.stl"/>
    <mesh name="obstacle_28" content_type="model/stl" file="obstacle_28.stl"/>
    <mesh name="obstacle_30_0" content_type="model/stl" file="obstacle_30_0.stl"/>
    <mesh name="obstacle_30_1" content_type="model/stl" file="obstacle_30_1.stl"/>
    <mesh name="obstacle_31_0" content_type="model/stl" file="obstacle_31_0.stl"/>
    <mesh name="obstacle_31_1" content_type="model/stl" file="obstacle_31_1.stl"/>
    <mesh name="obstacle_31_2" content_type="model/stl" file="obstacle_31_2.stl"/>
    <mesh name="obstacle_31_3" content_type="model/stl" file="obstacle_31_3.stl"/>
    <mesh name="obstacle_33" content_type="model/stl" file="obstacle_33.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="4.1357 0.075 0.3" pos="-2.7758 1.5156 0.3" quat="0.432079 0 0 0.901836" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="4.1357 0.075 0.3" pos="-1.6657 2.4083 0.3" quat="0.432079 0 0 0.901836" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.9287 0.075 0.3" pos="-6.5982 -1.6211 0.3" quat="0.490267 0 0 -0.871572" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="4.6637 0.075 0.3" pos="-1.9831 5.9738 0.3" quat="0.490267 0 0 -0.871572" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="2.0665 0.075 0.3" pos="-1.5455 -0.4752 0.3" quat="0.382311 0 0 -0.924034" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="3.6321 0.075 0.3" pos="3.3639 4.4259 0.3" quat="0.382311 0 0 -0.924034" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="3.8682 0.075 0.3" pos="4.6473 -5.6672 0.3" quat="0.00719626 0 0 -0.999974" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_7" class="obstacle" size="3.8682 0.075 0.3" pos="4.6288 -4.3824 0.3" quat="0.00719626 0 0 -0.999974" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_8" class="obstacle" size="0.7694 0.3" pos="1.7811 2.0702 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" pos="0.4061 1.0705 0" quat="0.0541199 0 0 -0.998534" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10" class="obstacle" size="0.7145 0.3" pos="0.0696 8.206 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" pos="-4.7705 0.6159 0" quat="0.999289 0 0 0.0376911" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12" class="obstacle" pos="-0.8715 -4.6277 0" quat="0.698713 0 0 0.715403" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13" class="obstacle" size="0.867 0.3" pos="5.45 -4.7464 0.3" type="cylinder"/>
    <geom name="obstacle_14_0" class="obstacle" pos="2.8129 1.8028 0" quat="0.558973 0 0 -0.829186" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="2.8129 1.8028 0" quat="0.558973 0 0 -0.829186" type="mesh" mesh="obstacle_14_1"/>
    <geom name="obstacle_15" class="obstacle" size="0.5362 0.3" pos="7.078 -7.9576 0.3" type="cylinder"/>
    <geom name="obstacle_16_0" class="obstacle" pos="-8.3165 0.5734 0" quat="0.294179 0 0 0.95575" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="-8.3165 0.5734 0" quat="0.294179 0 0 0.95575" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_17" class="obstacle" size="0.3038 0.1991 0.3" pos="-6.0468 2.4668 0.3" quat="0.504451 0 0 -0.86344" type="box"/>
    <geom name="obstacle_18" class="obstacle" pos="6.9179 1.8736 0" quat="0.627 0 0 -0.779019" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="0.8874 0.7822 0.3" pos="2.8469 3.3951 0.3" quat="0.766803 0 0 0.641882" type="box"/>
    <geom name="obstacle_20" class="obstacle" pos="-1.6082 2.8153 0" quat="0.835832 0 0 0.548986" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" pos="-1.5334 2.9418 0" quat="0.271592 0 0 -0.962413" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" pos="6.9518 -1.8953 0" quat="0.445557 0 0 -0.895254" type="mesh" mesh="obstacle_22"/>
    <geom name="obstacle_23" class="obstacle" size="0.2982 0.277 0.3" pos="-5.0008 7.0321 0.3" quat="0.887203 0 0 -0.46138" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="0.8149 0.3" pos="-7.6422 -2.5516 0.3" type="cylinder"/>
    <geom name="obstacle_25" class="obstacle" size="0.819 0.3" pos="-4.6492 -7.4077 0.3" type="cylinder"/>
    <geom name="obstacle_26" class="obstacle" pos="-1.7188 2.7581 0" quat="0.373423 0 0 -0.927661" type="mesh" mesh="obstacle_26"/>
    <geom name="obstacle_27" class="obstacle" size="0.8087 0.4999 0.3" pos="-2.1857 -0.1805 0.3" quat="0.496269 0 0 -0.868169" type="box"/>
    <geom name="obstacle_28" class="obstacle" pos="-5.057 -5.101 0" quat="0.912844 0 0 0.408308" type="mesh" mesh="obstacle_28"/>
    <geom name="obstacle_29" class="obstacle" size="0.7909 0.3" pos="1.9671 -2.4179 0.3" type="cylinder"/>
    <geom name="obstacle_30_0" class="obstacle" pos="-1.4052 3.4646 0" quat="0.850243 0 0 -0.526391" type="mesh" mesh="obstacle_30_0"/>
    <geom name="obstacle_30_1" class="obstacle" pos="-1.4052 3.4646 0" quat="0.850243 0 0 -0.526391" type="mesh" mesh="obstacle_30_1"/>
    <geom name="obstacle_31_0" class="obstacle" pos="-6.3783 -2.1922 0" quat="0.0791136 0 0 0.996866" type="mesh" mesh="obstacle_31_0"/>
    <geom name="obstacle_31_1" class="obstacle" pos="-6.3783 -2.1922 0" quat="0.0791136 0 0 0.996866" type="mesh" mesh="obstacle_31_1"/>
    <geom name="obstacle_31_2" class="obstacle" pos="-6.3783 -2.1922 0" quat="0.0791136 0 0 0.996866" type="mesh" mesh="obstacle_31_2"/>
    <geom name="obstacle_31_3" class="obstacle" pos="-6.3783 -2.1922 0" quat="0.0791136 0 0 0.996866" type="mesh" mesh="obstacle_31_3"/>
    <geom name="obstacle_32" class="obstacle" size="0.5883 0.2068 0.3" pos="-6.1413 2.8495 0.3" quat="0.734477 0 0 0.678633" type="box"/>
    <geom name="obstacle_33" class="obstacle" pos="2.8278 4.8003 0" quat="0.383097 0 0 -0.923708" type="mesh" mesh="obstacle_33"/>
    <geom name="obstacle_34" class="obstacle" size="1.1583 0.537 0.3" pos="2.4798 -1.9402 0.3" quat="0.297713 0 0 -0.954655" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
