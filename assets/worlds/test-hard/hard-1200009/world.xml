<mujoco model="hard-1200009">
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
    <mesh name="obstacle_7" content_type="model/stl" file="obstacle_7.stl"/>
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_19" content_type="model/stl" file="obstacle_19.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_20_2" content_type="model/stl" file="obstacle_20_2.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_24_0" content_type="model/stl" file="obstacle_24_0.stl"/>
    <mesh name="obstacle_24_1" content_type="model/stl" file="obstacle_24_1.stl"/>
    <mesh name="obstacle_25_0" content_type="model/stl" file="obstacle_25_0.stl"/>
    <mesh name="obstacle_25_1" content_type="model/stl" file="obstacle_25_1.stl"/>
    <mesh name="obstacle_26_0" content_type="model/stl" file="obstacle_26_0.stl"/>
    <mesh name="obstacle_26_1" content_type="model/stl" file="obstacle_26_1.stl"/>
    <mesh name="obstacle_32" content_type="model/stl" file="obstacle_32.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.9701 0.075 0.3" pos="-1.5756 0.5229 0.3" quat="0.987934 0 0 -0.154874" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.2075 0.075 0.3" pos="-7.8735 2.5474 0.3" quat="0.987934 0 0 -0.154874" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.0575 0.075 0.3" pos="2.2811 1.8657 0.3" quat="0.974649 0 0 -0.22374" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.7084 0.075 0.3" pos="-4.1354 4.9754 0.3" quat="0.974649 0 0 -0.22374" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="2.5808 0.075 0.3" pos="0.2991 0.6632 0.3" quat="0.921256 0 0 -0.388958" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="2.5742 0.075 0.3" pos="-4.3233 5.4134 0.3" quat="0.921256 0 0 -0.388958" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="0.7553 0.3" pos="4.2423 0.9444 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" pos="1.5159 -4.0202 0" quat="0.439055 0 0 -0.89846" type="mesh" mesh="obstacle_7"/>
    <geom name="obstacle_8" class="obstacle" size="0.3806 0.3" pos="1.6105 2.0934 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.8299 0.5954 0.3" pos="1.4655 5.3551 0.3" quat="0.492793 0 0 0.870147" type="box"/>
    <geom name="obstacle_10" class="obstacle" pos="-3.4004 4.1905 0" quat="0.307958 0 0 0.9514" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" pos="-6.5313 -4.1986 0" quat="0.873914 0 0 0.486081" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12" class="obstacle" pos="-2.4167 -6.405 0" quat="0.174843 0 0 0.984596" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13" class="obstacle" size="0.7135 0.3" pos="0.7289 4.7708 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="0.714 0.2919 0.3" pos="-3.0089 0.7755 0.3" quat="0.79569 0 0 0.605704" type="box"/>
    <geom name="obstacle_15_0" class="obstacle" pos="6.7353 4.474 0" quat="0.937019 0 0 -0.349278" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="6.7353 4.474 0" quat="0.937019 0 0 -0.349278" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_16_0" class="obstacle" pos="-4.8951 -7.0445 0" quat="0.308386 0 0 -0.951261" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="-4.8951 -7.0445 0" quat="0.308386 0 0 -0.951261" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_17" class="obstacle" size="0.6192 0.3" pos="-4.0088 4.7808 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="0.2979 0.2632 0.3" pos="5.4296 -5.1466 0.3" quat="0.82559 0 0 0.564271" type="box"/>
    <geom name="obstacle_19" class="obstacle" pos="-2.7275 0.3777 0" quat="0.468504 0 0 0.883462" type="mesh" mesh="obstacle_19"/>
    <geom name="obstacle_20_0" class="obstacle" pos="7.849 -6.3801 0" quat="0.303579 0 0 0.952806" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="7.849 -6.3801 0" quat="0.303579 0 0 0.952806" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_20_2" class="obstacle" pos="7.849 -6.3801 0" quat="0.303579 0 0 0.952806" type="mesh" mesh="obstacle_20_2"/>
    <geom name="obstacle_21" class="obstacle" pos="5.7687 7.8073 0" quat="0.870711 0 0 0.491795" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" size="0.3536 0.3307 0.3" pos="4.0056 -1.5591 0.3" quat="0.986096 0 0 -0.166176" type="box"/>
    <geom name="obstacle_23" class="obstacle" pos="-4.2245 4.0854 0" quat="0.964342 0 0 -0.264659" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24_0" class="obstacle" pos="-3.6134 4.7894 0" quat="0.999925 0 0 0.0122497" type="mesh" mesh="obstacle_24_0"/>
    <geom name="obstacle_24_1" class="obstacle" pos="-3.6134 4.7894 0" quat="0.999925 0 0 0.0122497" type="mesh" mesh="obstacle_24_1"/>
    <geom name="obstacle_25_0" class="obstacle" pos="7.8711 -2.6029 0" quat="0.731996 0 0 -0.681309" type="mesh" mesh="obstacle_25_0"/>
    <geom name="obstacle_25_1" class="obstacle" pos="7.8711 -2.6029 0" quat="0.731996 0 0 -0.681309" type="mesh" mesh="obstacle_25_1"/>
    <geom name="obstacle_26_0" class="obstacle" pos="-3.2024 0.6394 0" quat="0.748002 0 0 0.663697" type="mesh" mesh="obstacle_26_0"/>
    <geom name="obstacle_26_1" class="obstacle" pos="-3.2024 0.6394 0" quat="0.748002 0 0 0.663697" type="mesh" mesh="obstacle_26_1"/>
    <geom name="obstacle_27" class="obstacle" size="0.4366 0.2013 0.3" pos="8.5683 6.9091 0.3" quat="0.603869 0 0 0.797083" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="1.1591 0.3" pos="-3.7184 4.0919 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.6001 0.3" pos="5.4007 -7.4422 0.3" type="cylinder"/>
    <geom name="obstacle_30" class="obstacle" size="1.0591 0.3" pos="-4.1178 4.4158 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" size="0.5053 0.3" pos="-2.8887 8.0873 0.3" type="cylinder"/>
    <geom name="obstacle_32" class="obstacle" pos="-3.1937 4.8611 0" quat="0.142608 0 0 -0.989779" type="mesh" mesh="obstacle_32"/>
    <geom name="obstacle_33" class="obstacle" size="0.613 0.4196 0.3" pos="-0.8388 -2.9744 0.3" quat="0.992303 0 0 0.123831" type="box"/>
    <geom name="obstacle_34" class="obstacle" size="0.7926 0.3" pos="-1.6227 -5.4698 0.3" type="cylinder"/>
    <geom name="obstacle_35" class="obstacle" size="0.6878 0.3" pos="4.1411 0.7679 0.3" type="cylinder"/>
    <geom name="obstacle_36" class="obstacle" size="0.6615 0.3" pos="-3.3196 4.4834 0.3" type="cylinder"/>
    <geom name="obstacle_37" class="obstacle" size="0.4929 0.3" pos="-2.2446 0.8532 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
