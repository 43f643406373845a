<mujoco model="hard-1200000">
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
    <mesh name="obstacle_4" content_type="model/stl" file="obstacle_4.stl"/>
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_23" content_type="model/stl" file="obstacle_23.stl"/>
    <mesh name="obstacle_24_0" content_type="model/stl" file="obstacle_24_0.stl"/>
    <mesh name="obstacle_24_1" content_type="model/stl" file="obstacle_24_1.stl"/>
    <mesh name="obstacle_28" content_type="model/stl" file="obstacle_28.stl"/>
    <mesh name="obstacle_30_0" content_type="model/stl" file="obstacle_30_0.stl"/>
    <mesh name="obstacle_30_1" content_type="model/stl" file="obstacle_30_1.stl"/>
    <mesh name="obstacle_30_2" content_type="model/stl" file="obstacle_30_2.stl"/>
    <mesh name="obstacle_31_0" content_type="model/stl" file="obstacle_31_0.stl"/>
    <mesh name="obstacle_31_1" content_type="model/stl" file="obstacle_31_1.stl"/>
    <mesh name="obstacle_32_0" content_type="model/stl" file="obstacle_32_0.stl"/>
    <mesh name="obstacle_32_1" content_type="model/stl" file="obstacle_32_1.stl"/>
    <mesh name="obstacle_34" content_type="model/stl" file="obstacle_34.stl"/>
    <mesh name="obstacle_37" content_type="model/stl" file="obstacle_37.stl"/>
    <mesh name="obstacle_40_0" content_type="model/stl" file="obstacle_40_0.stl"/>
    <mesh name="obstacle_40_1" content_type="model/stl" file="obstacle_40_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.362 0.075 0.3" pos="-4.4546 0.0626 0.3" quat="0.304293 0 0 0.952578" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.362 0.075 0.3" pos="-3.5636 1.3148 0.3" quat="0.304293 0 0 0.952578" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.2661 0.075 0.3" pos="-3.7702 -1.7185 0.3" quat="0.527662 0 0 -0.849454" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.3838 0.075 0.3" pos="-0.1938 5.5158 0.3" quat="0.527662 0 0 -0.849454" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" pos="1.322 8.4918 0" quat="0.947155 0 0 0.320777" type="mesh" mesh="obstacle_4"/>
    <geom name="obstacle_5" class="obstacle" pos="-6.1229 -0.2935 0" quat="0.268221 0 0 -0.963357" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" size="0.4497 0.4492 0.3" pos="1.4513 -2.3482 0.3" quat="0.57716 0 0 0.816631" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.4307 0.3" pos="4.2789 -2.4653 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.5317 0.4965 0.3" pos="3.0318 2.8735 0.3" quat="0.0636034 0 0 0.997975" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.382 0.3" pos="-7.5809 -6.9051 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.5787 0.3" pos="-6.9829 4.6149 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.9208 0.3" pos="-4.5999 3.1625 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.6699 0.4305 0.3" pos="-4.5378 2.7531 0.3" quat="0.0537704 0 0 -0.998553" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.6959 0.6446 0.3" pos="-6.8558 0.9853 0.3" quat="0.205815 0 0 0.978591" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="1.0357 0.8459 0.3" pos="1.7569 3.6864 0.3" quat="0.250451 0 0 -0.968129" type="box"/>
    <geom name="obstacle_15_0" class="obstacle" pos="-2.3888 8.3248 0" quat="0.325695 0 0 -0.945475" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="-2.3888 8.3248 0" quat="0.325695 0 0 -0.945475" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_16" class="obstacle" size="0.5769 0.3" pos="-4.8099 -8.358 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.4147 0.3" pos="-4.1252 2.0049 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="0.6031 0.5165 0.3" pos="7.5142 1.7288 0.3" quat="0.999293 0 0 0.0375911" type="box"/>
    <geom name="obstacle_19" class="obstacle" size="0.4798 0.1921 0.3" pos="5.2742 1.6518 0.3" quat="0.868786 0 0 -0.495187" type="box"/>
    <geom name="obstacle_20" class="obstacle" size="1.055 0.3469 0.3" pos="-7.3086 7.4515 0.3" quat="0.987575 0 0 0.157146" type="box"/>
    <geom name="obstacle_21" class="obstacle" size="0.5233 0.4593 0.3" pos="-0.9503 -7.7737 0.3" quat="0.565506 0 0 -0.824744" type="box"/>
    <geom name="obstacle_22" class="obstacle" size="0.5716 0.5056 0.3" pos="3.4417 6.3455 0.3" quat="0.991062 0 0 -0.133401" type="box"/>
    <geom name="obstacle_23" class="obstacle" pos="6.2937 4.5647 0" quat="0.92922 0 0 -0.369527" type="mesh" mesh="obstacle_23"/>
    <geom name="obstacle_24_0" class="obstacle" pos="-3.3265 -1.5771 0" quat="0.283073 0 0 0.959098" type="mesh" mesh="obstacle_24_0"/>
    <geom name="obstacle_24_1" class="obstacle" pos="-3.3265 -1.5771 0" quat="0.283073 0 0 0.959098" type="mesh" mesh="obstacle_24_1"/>
    <geom name="obstacle_25" class="obstacle" size="0.7262 0.3271 0.3" pos="-1.7436 0.5446 0.3" quat="0.964395 0 0 -0.264466" type="box"/>
    <geom name="obstacle_26" class="obstacle" size="0.9097 0.5613 0.3" pos="-4.163 2.662 0.3" quat="0.17814 0 0 0.984005" type="box"/>
    <geom name="obstacle_27" class="obstacle" size="0.95 0.5733 0.3" pos="1.4219 -6.8395 0.3" quat="0.857143 0 0 -0.515079" type="box"/>
    <geom name="obstacle_28" class="obstacle" pos="-4.4362 -7.1142 0" quat="0.431582 0 0 0.902073" type="mesh" mesh="obstacle_28"/>
    <geom name="obstacle_29" class="obstacle" size="0.7663 0.3" pos="6.9737 5.1607 0.3" type="cylinder"/>
    <geom name="obstacle_30_0" class="obstacle" pos="-0.3186 -3.9967 0" quat="0.941514 0 0 0.336973" type="mesh" mesh="obstacle_30_0"/>
    <geom name="obstacle_30_1" class="obstacle" pos="-0.3186 -3.9967 0" quat="0.941514 0 0 0.336973" type="mesh" mesh="obstacle_30_1"/>
    <geom name="obstacle_30_2" class="obstacle" pos="-0.3186 -3.9967 0" quat="0.941514 0 0 0.336973" type="mesh" mesh="obstacle_30_2"/>
    <geom name="obstacle_31_0" class="obstacle" pos="7.641 1.8886 0" quat="0.381803 0 0 0.924244" type="mesh" mesh="obstacle_31_0"/>
    <geom name="obstacle_31_1" class="obstacle" pos="7.641 1.8886 0" quat="0.381803 0 0 0.924244" type="mesh" mesh="obstacle_31_1"/>
    <geom name="obstacle_32_0" class="obstacle" pos="-4.847 2.4509 0" quat="0.880538 0 0 0.473975" type="mesh" mesh="obstacle_32_0"/>
    <geom name="obstacle_32_1" class="obstacle" pos="-4.847 2.4509 0" quat="0.880538 0 0 0.473975" type="mesh" mesh="obstacle_32_1"/>
    <geom name="obstacle_33" class="obstacle" size="0.4169 0.3" pos="-6.1401 0.7704 0.3" type="cylinder"/>
    <geom name="obstacle_34" class="obstacle" pos="5.046 -1.378 0" quat="0.91738 0 0 0.398013" type="mesh" mesh="obstacle_34"/>
    <geom name="obstacle_35" class="obstacle" size="0.6645 0.3" pos="0.3138 6.7044 0.3" type="cylinder"/>
    <geom name="obstacle_36" class="obstacle" size="0.3234 0.3" pos="4.705 -6.2453 0.3" type="cylinder"/>
    <geom name="obstacle_37" class="obstacle" pos="-2.3455 -0.5987 0" quat="0.731416 0 0 0.681931" type="mesh" mesh="obstacle_37"/>
    <geom name="obstacle_38" class="obstacle" size="0.5906 0.3" pos="-3.6324 -6.2319 0.3" type="cylinder"/>
    <geom name="obstacle_39" class="obstacle" size="0.8029 0.3" pos="-6.9065 1.2947 0.3" type="cylinder"/>
    <geom name="obstacle_40_0" class="obstacle" pos="-2.2802 5.5482 0" quat="0.881035 0 0 -0.473051" type="mesh" mesh="obstacle_40_0"/>
    <geom name="obstacle_40_1" class="obstacle" pos="-2.2802 5.5482 0" quat="0.881035 0 0 -0.473051" type="mesh" mesh="obstacle_40_1"/>
    <geom name="obstacle_41" class="obstacle" size="0.2659 0.3" pos="7.6135 7.7613 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
