<mujoco model="hard-1200007">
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
    <mesh name="obstacle_12_0" content_type="model/stl" file="obstacle_12_0.stl"/>
    <mesh name="obstacle_12_1" content_type="model/stl" file="obstacle_12_1.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_22_0" content_type="model/stl" file="obstacle_22_0.stl"/>
    <mesh name="obstacle_22_1" content_type="model/stl" file="obstacle_22_1.stl"/>
    <mesh name="obstacle_25_0" content_type="model/stl" file="obstacle_25_0.stl"/>
    <mesh name="obstacle_25_1" content_type="model/stl" file="obstacle_25_1.stl"/>
    <mesh name="obstacle_33_0" content_type="model/stl" file="obstacle_33_0.stl"/>
    <mesh name="obstacle_33_1" content_type="model/stl" file="obstacle_33_1.stl"/>
    <mesh name="obstacle_36_0" content_type="model/stl" file="obstacle_36_0.stl"/>
    <mesh name="obstacle_36_1" content_type="model/stl" file="obstacle_36_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.0382 0.075 0.3" pos="-8.0316 -1.1348 0.3" quat="0.152054 0 0 -0.988372" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="3.1322 0.075 0.3" pos="-1.7461 0.8464 0.3" quat="0.152054 0 0 -0.988372" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="4.3692 0.075 0.3" pos="-8.0199 -2.1626 0.3" quat="0.759241 0 0 0.650809" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="4.3692 0.075 0.3" pos="-6.747 -2.3595 0.3" quat="0.759241 0 0 0.650809" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="2.6523 0.075 0.3" pos="-7.3562 -1.3481 0.3" quat="0.0607589 0 0 0.998152" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="4.2363 0.075 0.3" pos="0.629 -2.3237 0.3" quat="0.0607589 0 0 0.998152" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="2.1525 0.075 0.3" pos="-8.0583 -1.249 0.3" quat="0.239787 0 0 0.970826" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_7" class="obstacle" size="4.2225 0.075 0.3" pos="-1.1247 -4.8966 0.3" quat="0.239787 0 0 0.970826" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_8" class="obstacle" size="1.0236 0.5646 0.3" pos="2.1208 6.6587 0.3" quat="0.342519 0 0 0.939511" type="box"/>
    <geom name="obstacle_9" class="obstacle" pos="-4.4579 0.3064 0" quat="0.339181 0 0 0.940721" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10" class="obstacle" size="0.6422 0.2617 0.3" pos="-5.0939 -4.9662 0.3" quat="0.108035 0 0 -0.994147" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.7002 0.3" pos="-7.047 4.6823 0.3" type="cylinder"/>
    <geom name="obstacle_12_0" class="obstacle" pos="-6.148 -7.9212 0" quat="0.211536 0 0 -0.97737" type="mesh" mesh="obstacle_12_0"/>
    <geom name="obstacle_12_1" class="obstacle" pos="-6.148 -7.9212 0" quat="0.211536 0 0 -0.97737" type="mesh" mesh="obstacle_12_1"/>
    <geom name="obstacle_13" class="obstacle" size="0.9054 0.8297 0.3" pos="-1.5977 1.673 0.3" quat="0.890023 0 0 -0.455915" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.5689 0.3" pos="-3.9426 0.1061 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.6322 0.3" pos="-2.1824 -3.9521 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.6678 0.4447 0.3" pos="-7.2346 7.5397 0.3" quat="0.951044 0 0 -0.309056" type="box"/>
    <geom name="obstacle_17" class="obstacle" pos="6.9855 -3.4731 0" quat="0.898919 0 0 -0.438114" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18_0" class="obstacle" pos="-2.1631 -5.9135 0" quat="0.902223 0 0 0.43127" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="-2.1631 -5.9135 0" quat="0.902223 0 0 0.43127" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_19_0" class="obstacle" pos="-2.3201 8.0898 0" quat="0.985602 0 0 -0.169084" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="-2.3201 8.0898 0" quat="0.985602 0 0 -0.169084" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_20" class="obstacle" size="1.2119 0.56 0.3" pos="7.0598 0.3041 0.3" quat="0.416277 0 0 -0.909238" type="box"/>
    <geom name="obstacle_21" class="obstacle" size="0.8166 0.3" pos="1.4171 -1.5543 0.3" type="cylinder"/>
    <geom name="obstacle_22_0" class="obstacle" pos="-5.5209 -4.5346 0" quat="0.839518 0 0 0.543331" type="mesh" mesh="obstacle_22_0"/>
    <geom name="obstacle_22_1" class="obstacle" pos="-5.5209 -4.5346 0" quat="0.839518 0 0 0.543331" type="mesh" mesh="obstacle_22_1"/>
    <geom name="obstacle_23" class="obstacle" size="1.2477 0.4097 0.3" pos="0.3186 -2.8726 0.3" quat="0.676608 0 0 0.736343" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="0.6334 0.3" pos="-2.0908 2.9537 0.3" type="cylinder"/>
    <geom name="obstacle_25_0" class="obstacle" pos="2.0215 -0.9725 0" quat="0.239107 0 0 0.970993" type="mesh" mesh="obstacle_25_0"/>
    <geom name="obstacle_25_1" class="obstacle" pos="2.0215 -0.9725 0" quat="0.239107 0 0 0.970993" type="mesh" mesh="obstacle_25_1"/>
    <geom name="obstacle_26" class="obstacle" size="0.6427 0.3" pos="-2.5386 -4.0206 0.3" type="cylinder"/>
    <geom name="obstacle_27" class="obstacle" size="0.3836 0.2417 0.3" pos="-4.0468 0.4944 0.3" quat="0.0772194 0 0 -0.997014" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="0.8515 0.3" pos="0.7769 -6.1735 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.3773 0.3" pos="-7.6763 1.9785 0.3" type="cylinder"/>
    <geom name="obstacle_30" class="obstacle" size="1.2683 0.3" pos="1.567 2.8504 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" size="0.3999 0.3" pos="-4.635 0.3088 0.3" type="cylinder"/>
    <geom name="obstacle_32" class="obstacle" size="1.0152 0.3" pos="-1.6178 1.7422 0.3" type="cylinder"/>
    <geom name="obstacle_33_0" class="obstacle" pos="-4.3098 0.7046 0" quat="0.79387 0 0 0.608088" type="mesh" mesh="obstacle_33_0"/>
    <geom name="obstacle_33_1" class="obstacle" pos="-4.3098 0.7046 0" quat="0.79387 0 0 0.608088" type="mesh" mesh="obstacle_33_1"/>
    <geom name="obstacle_34" class="obstacle" size="0.4521 0.1964 0.3" pos="8.3268 3.6452 0.3" quat="0.312616 0 0 -0.949879" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="0.5525 0.3" pos="-4.3291 0.609 0.3" type="cylinder"/>
    <geom name="obstacle_36_0" class="obstacle" pos="8.2509 7.0544 0" quat="0.984491 0 0 -0.175437" type="mesh" mesh="obstacle_36_0"/>
    <geom name="obstacle_36_1" class="obstacle" pos="8.2509 7.0544 0" quat="0.984491 0 0 -0.175437" type="mesh" mesh="obstacle_36_1"/>
    <geom name="obstacle_37" class="obstacle" size="0.3212 0.2831 0.3" pos="-1.9779 -4.1868 0.3" quat="0.403873 0 0 -0.914815" type="box"/>
    <geom name="obstacle_38" class="obstacle" size="1.0182 0.4244 0.3" pos="5.938 -0.5713 0.3" quat="0.766001 0 0 0.64284" type="box"/>
    <geom name="obstacle_39" class="obstacle" size="0.3637 0.2883 0.3" pos="-6.3882 -8.5117 0.3" quat="0.111514 0 0 -0.993763" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
