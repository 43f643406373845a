<mujoco model="medium-1100006">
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
    <mesh name="obstacle_1" content_type="model/stl" file="obstacle_1.stl"/>
    <mesh name="obstacle_9" content_type="model/stl" file="obstacle_9.stl"/>
    <mesh name="obstacle_10_0" content_type="model/stl" file="obstacle_10_0.stl"/>
    <mesh name="obstacle_10_1" content_type="model/stl" file="obstacle_10_1.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_20_2" content_type="model/stl" file="obstacle_20_2.stl"/>
    <mesh name="obstacle_21_0" content_type="model/stl" file="obstacle_21_0.stl"/>
    <mesh name="obstacle_21_1" content_type="model/stl" file="obstacle_21_1.stl"/>
    <mesh name="obstacle_21_2" content_type="model/stl" file="obstacle_21_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.378 0.3" pos="0.4213 -4.3495 0.3" type="cylinder"/>
    <geom name="obstacle_1" class="obstacle" pos="3.5282 -5.7442 0" quat="0.264607 0 0 0.964356" type="mesh" mesh="obstacle_1"/>
    <geom name="obstacle_2" class="obstacle" size="0.3933 0.1678 0.3" pos="-1.579 -7.8393 0.3" quat="0.981615 0 0 -0.190872" type="box"/>
    <geom name="obstacle_3" class="obstacle" size="0.6374 0.3429 0.3" pos="-1.174 -7.6866 0.3" quat="0.611691 0 0 -0.791097" type="box"/>
    <geom name="obstacle_4" class="obstacle" size="0.6368 0.3" pos="7.7819 -4.9297 0.3" type="cylinder"/>
    <geom name="obstacle_5" class="obstacle" size="0.4288 0.2245 0.3" pos="2.7318 0.8285 0.3" quat="0.273179 0 0 0.961963" type="box"/>
    <geom name="obstacle_6" class="obstacle" size="0.2592 0.3" pos="6.0525 -7.8077 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.3138 0.3" pos="-5.0255 3.2759 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.7691 0.4368 0.3" pos="-1.9421 7.8762 0.3" quat="0.790513 0 0 -0.612445" type="box"/>
    <geom name="obstacle_9" class="obstacle" pos="-7.6924 3.644 0" quat="0.668691 0 0 0.743541" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10_0" class="obstacle" pos="0.8244 -8.0791 0" quat="0.525495 0 0 0.850797" type="mesh" mesh="obstacle_10_0"/>
    <geom name="obstacle_10_1" class="obstacle" pos="0.8244 -8.0791 0" quat="0.525495 0 0 0.850797" type="mesh" mesh="obstacle_10_1"/>
    <geom name="obstacle_11" class="obstacle" pos="-0.1082 -1.6311 0" quat="0.970729 0 0 0.240179" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12" class="obstacle" pos="-3.7579 0.6772 0" quat="0.946156 0 0 -0.323712" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13" class="obstacle" size="0.6336 0.4811 0.3" pos="3.331 6.6099 0.3" quat="0.419093 0 0 0.907943" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.339 0.3172 0.3" pos="5.798 -1.3615 0.3" quat="0.0599104 0 0 0.998204" type="box"/>
    <geom name="obstacle_15" class="obstacle" size="0.2692 0.2417 0.3" pos="0.5706 4.7888 0.3" quat="0.66418 0 0 -0.747573" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.2791 0.3" pos="5.6084 -7.9772 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" pos="-5.4938 -5.3724 0" quat="1 0 0 -0.00095" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18" class="obstacle" pos="-6.6825 0.5693 0" quat="0.381387 0 0 0.924415" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="0.2203 0.3" pos="0.7353 -6.2376 0.3" type="cylinder"/>
    <geom name="obstacle_20_0" class="obstacle" pos="0.9772 -6.154 0" quat="0.999347 0 0 0.0361421" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="0.9772 -6.154 0" quat="0.999347 0 0 0.0361421" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_20_2" class="obstacle" pos="0.9772 -6.154 0" quat="0.999347 0 0 0.0361421" type="mesh" mesh="obstacle_20_2"/>
    <geom name="obstacle_21_0" class="obstacle" pos="3.2659 -6.6063 0" quat="0.0780668 0 0 -0.996948" type="mesh" mesh="obstacle_21_0"/>
    <geom name="obstacle_21_1" class="obstacle" pos="3.2659 -6.6063 0" quat="0.0780668 0 0 -0.996948" type="mesh" mesh="obstacle_21_1"/>
    <geom name="obstacle_21_2" class="obstacle" pos="3.2659 -6.6063 0" quat="0.0780668 0 0 -0.996948" type="mesh" mesh="obstacle_21_2"/>
    <geom name="obstacle_22" class="obstacle" size="0.5745 0.4711 0.3" pos="-2.4297 -3.4736 0.3" quat="0.795509 0 0 0.605942" type="box"/>
    <geom name="obstacle_23" class="obstacle" size="0.735 0.3 0.3" pos="-3.3607 -3.8943 0.3" quat="0.30967 0 0 0.950844" type="box"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
