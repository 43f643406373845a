<mujoco model="hard-1200011">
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
    <mesh name="obstacle_6_0" content_type="model/stl" file="obstacle_6_0.stl"/>
    <mesh name="obstacle_6_1" content_type="model/stl" file="obstacle_6_1.stl"/>
    <mesh name="obstacle_7" content_type="model/stl" file="obstacle_7.stl"/>
    <mesh name="obstacle_12" content_type="model/stl" file="obstacle_12.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
    <mesh name="obstacle_18_2" content_type="model/stl" file="obstacle_18_2.stl"/>
    <mesh name="obstacle_20_0" content_type="model/stl" file="obstacle_20_0.stl"/>
    <mesh name="obstacle_20_1" content_type="model/stl" file="obstacle_20_1.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
    <mesh name="obstacle_26" content_type="model/stl" file="obstacle_26.stl"/>
    <mesh name="obstacle_34_0" content_type="model/stl" file="obstacle_34_0.stl"/>
    <mesh name="obstacle_34_1" content_type="model/stl" file="obstacle_34_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.8003 0.075 0.3" pos="-2.3888 7.8915 0.3" quat="0.400714 0 0 0.916203" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.187 0.075 0.3" pos="1.8927 3.2609 0.3" quat="0.400714 0 0 0.916203" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.6717 0.075 0.3" pos="6.3429 -2.4294 0.3" quat="0.922766 0 0 -0.385362" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.6717 0.075 0.3" pos="5.4175 -3.3441 0.3" quat="0.922766 0 0 -0.385362" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="4.1941 0.075 0.3" pos="0.6235 3.9496 0.3" quat="0.914268 0 0 0.405111" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="4.1941 0.075 0.3" pos="1.5491 3.1101 0.3" quat="0.914268 0 0 0.405111" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6_0" class="obstacle" pos="0.0426 -2.0049 0" quat="0.503069 0 0 0.864246" type="mesh" mesh="obstacle_6_0"/>
    <geom name="obstacle_6_1" class="obstacle" pos="0.0426 -2.0049 0" quat="0.503069 0 0 0.864246" type="mesh" mesh="obstacle_6_1"/>
    <geom name="obstacle_7" class="obstacle" pos="-0.0811 -2.1831 0" quat="0.994566 0 0 0.104111" type="mesh" mesh="obstacle_7"/>
    <geom name="obstacle_8" class="obstacle" size="0.5281 0.3" pos="-0.4852 -2.4025 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.6016 0.3" pos="-1.6146 -7.3305 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.8807 0.3" pos="-5.3938 4.3672 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.4372 0.3598 0.3" pos="-4.4784 1.2827 0.3" quat="0.999708 0 0 -0.0241477" type="box"/>
    <geom name="obstacle_12" class="obstacle" pos="-1.8378 0.3636 0" quat="0.787194 0 0 -0.616705" type="mesh" mesh="obstacle_12"/>
    <geom name="obstacle_13_0" class="obstacle" pos="7.8195 -0.6902 0" quat="0.955203 0 0 0.29595" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="7.8195 -0.6902 0" quat="0.955203 0 0 0.29595" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_14" class="obstacle" size="0.7021 0.5168 0.3" pos="0.6979 -1.9934 0.3" quat="0.971847 0 0 -0.235614" type="box"/>
    <geom name="obstacle_15" class="obstacle" size="0.6226 0.6167 0.3" pos="-0.7338 6.3862 0.3" quat="0.98151 0 0 0.191411" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.9174 0.7244 0.3" pos="-2.7227 -7.522 0.3" quat="0.999962 0 0 0.00869989" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.7051 0.3" pos="5.7903 2.524 0.3" type="cylinder"/>
    <geom name="obstacle_18_0" class="obstacle" pos="5.4881 8.5364 0" quat="0.639883 0 0 -0.768472" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="5.4881 8.5364 0" quat="0.639883 0 0 -0.768472" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_18_2" class="obstacle" pos="5.4881 8.5364 0" quat="0.639883 0 0 -0.768472" type="mesh" mesh="obstacle_18_2"/>
    <geom name="obstacle_19" class="obstacle" size="0.6966 0.3" pos="-1.9136 -7.81 0.3" type="cylinder"/>
    <geom name="obstacle_20_0" class="obstacle" pos="0.4095 -1.838 0" quat="0.425348 0 0 -0.90503" type="mesh" mesh="obstacle_20_0"/>
    <geom name="obstacle_20_1" class="obstacle" pos="0.4095 -1.838 0" quat="0.425348 0 0 -0.90503" type="mesh" mesh="obstacle_20_1"/>
    <geom name="obstacle_21" class="obstacle" size="0.6085 0.4825 0.3" pos="2.9192 -7.3692 0.3" quat="0.788703 0 0 -0.614774" type="box"/>
    <geom name="obstacle_22" class="obstacle" pos="7.8353 6.7577 0" quat="0.247207 0 0 -0.968963" type="mesh" mesh="obstacle_22"/>
    <geom name="obstacle_23" class="obstacle" size="0.5172 0.3" pos="2.0869 0.5809 0.3" type="cylinder"/>
    <geom name="obstacle_24" class="obstacle" size="0.6506 0.564 0.3" pos="0.2093 -1.9621 0.3" quat="0.0620065 0 0 -0.998076" type="box"/>
    <geom name="obstacle_25" class="obstacle" size="0.3965 0.2051 0.3" pos="-2.724 2.8846 0.3" quat="0.945864 0 0 -0.324563" type="box"/>
    <geom name="obstacle_26" class="obstacle" pos="-4.7244 1.795 0" quat="0.0888789 0 0 0.996042" type="mesh" mesh="obstacle_26"/>
    <geom name="obstacle_27" class="obstacle" size="0.5969 0.3113 0.3" pos="-6.3051 6.4483 0.3" quat="0.1744 0 0 -0.984675" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="0.8083 0.8012 0.3" pos="2.4947 5.5684 0.3" quat="0.952653 0 0 0.304059" type="box"/>
    <geom name="obstacle_29" class="obstacle" size="0.7839 0.3" pos="-1.0397 0.867 0.3" type="cylinder"/>
    <geom name="obstacle_30" class="obstacle" size="0.8382 0.3" pos="2.6575 5.5817 0.3" type="cylinder"/>
    <geom name="obstacle_31" class="obstacle" size="0.8927 0.5738 0.3" pos="2.8944 5.7196 0.3" quat="0.936161 0 0 -0.351572" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.8112 0.7724 0.3" pos="3.2575 5.9258 0.3" quat="0.283696 0 0 -0.958914" type="box"/>
    <geom name="obstacle_33" class="obstacle" size="0.5341 0.52 0.3" pos="-2.0751 -7.0081 0.3" quat="0.0730811 0 0 -0.997326" type="box"/>
    <geom name="obstacle_34_0" class="obstacle" pos="1.233 -6.1675 0" quat="0.051124 0 0 0.998692" type="mesh" mesh="obstacle_34_0"/>
    <geom name="obstacle_34_1" class="obstacle" pos="1.233 -6.1675 0" quat="0.051124 0 0 0.998692" type="mesh" mesh="obstacle_34_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
