<mujoco model="hard-1200003">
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
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
    <mesh name="obstacle_19" content_type="model/stl" file="obstacle_19.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_25_0" content_type="model/stl" file="obstacle_25_0.stl"/>
    <mesh name="obstacle_25_1" content_type="model/stl" file="obstacle_25_1.stl"/>
    <mesh name="obstacle_25_2" content_type="model/stl" file="obstacle_25_2.stl"/>
    <mesh name="obstacle_29" content_type="model/stl" file="obstacle_29.stl"/>
    <mesh name="obstacle_32_0" content_type="model/stl" file="obstacle_32_0.stl"/>
    <mesh name="obstacle_32_1" content_type="model/stl" file="obstacle_32_1.stl"/>
    <mesh name="obstacle_33" content_type="model/stl" file="obstacle_33.stl"/>
    <mesh name="obstacle_34_0" content_type="model/stl" file="obstacle_34_0.stl"/>
    <mesh name="obstacle_34_1" content_type="model/stl" file="obstacle_34_1.stl"/>
    <mesh name="obstacle_34_2" content_type="model/stl" file="obstacle_34_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="3.2428 0.075 0.3" pos="-2.8137 1.8799 0.3" quat="0.964143 0 0 0.265382" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="3.2428 0.075 0.3" pos="-2.2123 0.8704 0.3" quat="0.964143 0 0 0.265382" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="4.0144 0.075 0.3" pos="2.1293 -3.2691 0.3" quat="0.0202449 0 0 -0.999795" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="1.2726 0.075 0.3" pos="8.7234 -3.0019 0.3" quat="0.0202449 0 0 -0.999795" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="4.0811 0.075 0.3" pos="1.424 -2.4283 0.3" quat="0.140134 0 0 -0.990133" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="1.7657 0.075 0.3" pos="8.2809 -0.4477 0.3" quat="0.140134 0 0 -0.990133" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="3.4909 0.075 0.3" pos="2.5997 -5.5054 0.3" quat="0.1711 0 0 -0.985254" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_7" class="obstacle" size="1.6228 0.075 0.3" pos="8.4451 -3.4121 0.3" quat="0.1711 0 0 -0.985254" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_8" class="obstacle" size="1.1843 0.6127 0.3" pos="-7.5416 2.6469 0.3" quat="0.203074 0 0 -0.979163" type="box"/>
    <geom name="obstacle_9" class="obstacle" pos="5.8117 0.5997 0" quat="0.926366 0 0 -0.376625" type="mesh" mesh="obstacle_9"/>
    <geom name="obstacle_10" class="obstacle" pos="5.5074 1.4523 0" quat="0.543832 0 0 -0.839194" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" pos="0.3867 6.8758 0" quat="0.626844 0 0 0.779145" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12" class="obstacle" size="0.3027 0.2253 0.3" pos="8.1431 1.5352 0.3" quat="0.318831 0 0 -0.947811" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.5175 0.3" pos="5.3763 0.3437 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="1.1441 0.66 0.3" pos="-5.3868 -5.8568 0.3" quat="0.0182953 0 0 0.999833" type="box"/>
    <geom name="obstacle_15" class="obstacle" pos="-2.2413 4.9321 0" quat="0.943966 0 0 -0.330044" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" size="0.3038 0.2734 0.3" pos="3.923 -5.248 0.3" quat="0.303055 0 0 0.952973" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="1.1107 0.4693 0.3" pos="4.2935 7.7744 0.3" quat="0.988696 0 0 -0.149932" type="box"/>
    <geom name="obstacle_18_0" class="obstacle" pos="7.5883 3.3599 0" quat="0.927436 0 0 -0.373983" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="7.5883 3.3599 0" quat="0.927436 0 0 -0.373983" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_19" class="obstacle" pos="3.9667 -7.4502 0" quat="0.447347 0 0 0.894361" type="mesh" mesh="obstacle_19"/>
    <geom name="obstacle_20" class="obstacle" size="0.3721 0.3" pos="6.0087 -5.8805 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" size="1.0544 0.8594 0.3" pos="-6.4589 -4.4108 0.3" quat="0.382912 0 0 -0.923785" type="box"/>
    <geom name="obstacle_22" class="obstacle" size="0.9639 0.9205 0.3" pos="-2.727 -3.4179 0.3" quat="0.613983 0 0 -0.78932" type="box"/>
    <geom name="obstacle_23" class="obstacle" pos="-7.3374 7.6668 0" quat="0.662683 0 0 0.7489" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24" class="obstacle" size="0.384 0.3" pos="-1.1785 8.5317 0.3" type="cylinder"/>
    <geom name="obstacle_25_0" class="obstacle" pos="3.8381 8.1247 0" quat="0.998601 0 0 0.0528753" type="mesh" mesh="obstacle_25_0"/>
    <geom name="obstacle_25_1" class="obstacle" pos="3.8381 8.1247 0" quat="0.998601 0 0 0.0528753" type="mesh" mesh="obstacle_25_1"/>
    <geom name="obstacle_25_2" class="obstacle" pos="3.8381 8.1247 0" quat="0.998601 0 0 0.0528753" type="mesh" mesh="obstacle_25_2"/>
    <geom name="obstacle_26" class="obstacle" size="0.947 0.3" pos="-3.4279 4.2154 0.3" type="cylinder"/>
    <geom name="obstacle_27" class="obstacle" size="0.3046 0.3" pos="2.6031 5.2623 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" size="0.618 0.2838 0.3" pos="-8.3349 1.6705 0.3" quat="0.753649 0 0 -0.657277" type="box"/>
    <geom name="obstacle_29" class="obstacle" pos="2.3941 5.4676 0" quat="0.724423 0 0 0.689356" type="mesh" mesh="obstacle_29"/>
    <geom name="obstacle_30" class="obstacle" size="1.0576 0.4845 0.3" pos="5.3648 0.6492 0.3" quat="0.0567658 0 0 -0.998388" type="box"/>
    <geom name="obstacle_31" class="obstacle" size="1.0803 0.3437 0.3" pos="8.5183 6.2736 0.3" quat="0.681307 0 0 -0.731998" type="box"/>
    <geom name="obstacle_32_0" class="obstacle" pos="-4.0814 8.6386 0" quat="0.978528 0 0 0.206112" type="mesh" mesh="obstacle_32_0"/>
    <geom name="obstacle_32_1" class="obstacle" pos="-4.0814 8.6386 0" quat="0.978528 0 0 0.206112" type="mesh" mesh="obstacle_32_1"/>
    <geom name="obstacle_33" class="obstacle" pos="-4.0248 0.9052 0" quat="0.353253 0 0 -0.935528" type="mesh" mesh="obstacle_33"/>
    <geom name="obstacle_34_0" class="obstacle" pos="-6.9139 3.9389 0" quat="0.985347 0 0 0.170562" type="mesh" mesh="obstacle_34_0"/>
    <geom name="obstacle_34_1" class="obstacle" pos="-6.9139 3.9389 0" quat="0.985347 0 0 0.170562" type="mesh" mesh="obstacle_34_1"/>
    <geom name="obstacle_34_2" class="obstacle" pos="-6.9139 3.9389 0" quat="0.985347 0 0 0.170562" type="mesh" mesh="obstacle_34_2"/>
    <geom name="obstacle_35" class="obstacle" size="0.6299 0.2034 0.3" pos="-1.8783 -3.511 0.3" quat="0.18807 0 0 0.982156" type="box"/>
    <geom name="obstacle_36" class="obstacle" size="0.2834 0.2508 0.3" pos="3.4776 8.2959 0.3" quat="0.981414 0 0 0.191902" type="box"/>
    <geom name="obstacle_37" class="obstacle" size="0.6416 0.2536 0.3" pos="-6.2056 -4.8705 0.3" quat="0.50958 0 0 -0.860423" type="box"/>
    <geom name="obstacle_38" class="obstacle" size="0.9127 0.3" pos="5.4429 1.0718 0.3" type="cylinder"/>
    <geom name="obstacle_39" class="obstacle" size="0.3965 0.3" pos="8.1401 1.3878 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
