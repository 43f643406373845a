<mujoco model="medium-1100013">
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
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
    <mesh name="obstacle_7" content_type="model/stl" file="obstacle_7.stl"/>
    <mesh name="obstacle_11_0" content_type="model/stl" file="obstacle_11_0.stl"/>
    <mesh name="obstacle_11_1" content_type="model/stl" file="obstacle_11_1.stl"/>
    <mesh name="obstacle_11_2" content_type="model/stl" file="obstacle_11_2.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_16_0" content_type="model/stl" file="obstacle_16_0.stl"/>
    <mesh name="obstacle_16_1" content_type="model/stl" file="obstacle_16_1.stl"/>
    <mesh name="obstacle_16_2" content_type="model/stl" file="obstacle_16_2.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_22_0" content_type="model/stl" file="obstacle_22_0.stl"/>
    <mesh name="obstacle_22_1" content_type="model/stl" file="obstacle_22_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.5261 0.3" pos="-0.9769 -1.5377 0.3" type="cylinder"/>
    <geom name="obstacle_1" class="obstacle" size="0.2671 0.2494 0.3" pos="3.0133 -5.2345 0.3" quat="0.862933 0 0 -0.505318" type="box"/>
    <geom name="obstacle_2" class="obstacle" size="0.2688 0.3" pos="-3.976 -4.7906 0.3" type="cylinder"/>
    <geom name="obstacle_3" class="obstacle" size="0.9806 0.3" pos="3.2241 -0.4713 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="0.7751 7.653 0" quat="0.977728 0 0 -0.209878" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="0.7751 7.653 0" quat="0.977728 0 0 -0.209878" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.5815 0.2026 0.3" pos="7.1706 3.6091 0.3" quat="0.0798114 0 0 0.99681" type="box"/>
    <geom name="obstacle_6_0" class="obstacle" pos="-7.9143 -4.1618 0" quat="0.454131 0 0 -0.890935" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="-7.9143 -4.1618 0" quat="0.454131 0 0 -0.890935" type="mesh" mesh="obstacle_6_1"/>
    <geom name="obstacle_7" class="obstacle" pos="-3.6865 5.845 0" quat="0.83753 0 0 0.546392" type="mesh" mesh="obstacle_7"/>
    <geom name="obstacle_8" class="obstacle" size="0.3967 0.3" pos="0.315 -7.8558 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.204 0.3" pos="-3.1842 1.6167 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.6064 0.3" pos="3.4547 6.9374 0.3" type="cylinder"/>
    <geom name="obstacle_11_0" class="obstacle" pos="5.6213 2.0155 0" quat="0.550862 0 0 0.834597" type="mesh" mesh="obstacle_11_0"/>
    <geom name="obstacle_11_1" class="obstacle" pos="5.6213 2.0155 0" quat="0.550862 0 0 0.834597" type="mesh" mesh="obstacle_11_1"/>
    <geom name="obstacle_11_2" class="obstacle" pos="5.6213 2.0155 0" quat="0.550862 0 0 0.834597" type="mesh" mesh="obstacle_11_2"/>
    <geom name="obstacle_12" class="obstacle" size="0.509 0.3" pos="4.448 -0.7507 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.3266 0.3" pos="6.7284 -4.5032 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" size="0.2478 0.3" pos="6.4211 -1.5137 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" pos="-5.8786 3.7648 0" quat="0.894202 0 0 -0.447663" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16_0" class="obstacle" pos="6.6492 3.5124 0" quat="0.408487 0 0 0.912764" type="mesh" mesh="obstacle_16_0"/>
    <geom name="obstacle_16_1" class="obstacle" pos="6.6492 3.5124 0" quat="0.408487 0 0 0.912764" type="mesh" mesh="obstacle_16_1"/>
    <geom name="obstacle_16_2" class="obstacle" pos="6.6492 3.5124 0" quat="0.408487 0 0 0.912764" type="mesh" mesh="obstacle_16_2"/>
    <geom name="obstacle_17" class="obstacle" pos="-7.3524 -1.5751 0" quat="0.999442 0 0 0.0333938" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18" class="obstacle" pos="1.9682 0.5143 0" quat="0.481746 0 0 0.876311" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="0.6331 0.3" pos="5.8871 -4.8028 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" size="0.9346 0.2958 0.3" pos="6.1092 -4.0004 0.3" quat="0.96298 0 0 -0.269573" type="box"/>
    <geom name="obstacle_21" class="obstacle" size="0.3538 0.3" pos="6.2736 -4.2578 0.3" type="cylinder"/>
    <geom name="obstacle_22_0" class="obstacle" pos="8.2123 1.825 0" quat="0.817206 0 0 0.576346" type="mesh" mesh="obstacle_22_0"/>
    <geom name="obstacle_22_1" class="obstacle" pos="8.2123 1.825 0" quat="0.817206 0 0 0.576346" type="mesh" mesh="obstacle_22_1"/>
    <geom name="obstacle_23" class="obstacle" size="0.5372 0.3" pos="6.2867 -7.4876 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
