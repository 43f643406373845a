<mujoco model="hard-1200006">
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
    <mesh name="obstacle_5" content_type="model/stl" file="obstacle_5.stl"/>
    <mesh name="obstacle_6" content_type="model/stl" file="obstacle_6.stl"/>
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_12_0" content_type="model/stl" file="obstacle_12_0.stl"/>
    <mesh name="obstacle_12_1" content_type="model/stl" file="obstacle_12_1.stl"/>
    <mesh name="obstacle_13" content_type="model/stl" file="obstacle_13.stl"/>
    <mesh name="obstacle_15_0" content_type="model/stl" file="obstacle_15_0.stl"/>
    <mesh name="obstacle_15_1" content_type="model/stl" file="obstacle_15_1.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
    <mesh name="obstacle_23_0" content_type="model/stl" file="obstacle_23_0.stl"/>
    <mesh name="obstacle_23_1" content_type="model/stl" file="obstacle_23_1.stl"/>
    <mesh name="obstacle_24_0" content_type="model/stl" file="obstacle_24_0.stl"/>
    <mesh name="obstacle_24_1" content_type="model/stl" file="obstacle_24_1.stl"/>
    <mesh name="obstacle_25_0" content_type="model/stl" file="obstacle_25_0.stl"/>
    <mesh name="obstacle_25_1" content_type="model/stl" file="obstacle_25_1.stl"/>
    <mesh name="obstacle_41" content_type="model/stl" file="obstacle_41.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.1269 0.075 0.3" pos="-0.9829 1.6104 0.3" quat="0.99394 0 0 0.109927" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.1269 0.075 0.3" pos="-0.6489 0.1188 0.3" quat="0.99394 0 0 0.109927" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="3.1789 0.075 0.3" pos="1.77 -4.2274 0.3" quat="0.958615 0 0 0.284706" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.1789 0.075 0.3" pos="2.4854 -5.3257 0.3" quat="0.958615 0 0 0.284706" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.54 0.3983 0.3" pos="1.4237 -6.6393 0.3" quat="0.979757 0 0 -0.200188" type="box"/>
    <geom name="obstacle_5" class="obstacle" pos="-2.2056 -0.3913 0" quat="0.348618 0 0 0.937265" type="mesh" mesh="obstacle_5"/>
    <geom name="obstacle_6" class="obstacle" pos="-2.8369 0.4081 0" quat="0.980265 0 0 0.197689" type="mesh" mesh="obstacle_6"/>
    <geom name="obstacle_7" class="obstacle" size="0.6761 0.4342 0.3" pos="0.8426 2.8508 0.3" quat="0.435097 0 0 -0.900383" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.375 0.3491 0.3" pos="4.4081 3.9039 0.3" quat="0.721105 0 0 0.692825" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.4921 0.264 0.3" pos="2.8396 1.0028 0.3" quat="0.742936 0 0 0.669362" type="box"/>
    <geom name="obstacle_10" class="obstacle" pos="-2.2264 -0.4702 0" quat="0.174597 0 0 -0.98464" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" pos="3.3753 -0.1079 0" quat="0.138302 0 0 -0.99039" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12_0" class="obstacle" pos="6.437 -7.7928 0" quat="0.201164 0 0 -0.979558" type="mesh" mesh="obstacle_12_0"/>
    <geom name="obstacle_12_1" class="obstacle" pos="6.437 -7.7928 0" quat="0.201164 0 0 -0.979558" type="mesh" mesh="obstacle_12_1"/>
    <geom name="obstacle_13" class="obstacle" pos="7.8467 1.7814 0" quat="0.0363883 0 0 -0.999338" type="mesh" mesh="obstacle_13"/>
    <geom name="obstacle_14" class="obstacle" size="0.9731 0.293 0.3" pos="0.6391 1.2456 0.3" quat="0.734104 0 0 0.679037" type="box"/>
    <geom name="obstacle_15_0" class="obstacle" pos="-4.8084 -6.2848 0" quat="0.99201 0 0 0.126163" type="mesh" mesh="obstacle_15_0"/>
    <geom name="obstacle_15_1" class="obstacle" pos="-4.8084 -6.2848 0" quat="0.99201 0 0 0.126163" type="mesh" mesh="obstacle_15_1"/>
    <geom name="obstacle_16" class="obstacle" size="0.3888 0.3663 0.3" pos="-3.4474 -8.2716 0.3" quat="0.985585 0 0 0.169182" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.5848 0.3" pos="3.6879 0.9931 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" pos="-6.4877 2.3966 0" quat="0.732064 0 0 0.681236" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19" class="obstacle" size="1.0465 0.3" pos="4.3136 6.6291 0.3" type="cylinder"/>
    <geom name="obstacle_20" class="obstacle" size="0.5366 0.3" pos="-5.9998 7.1457 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" pos="4.5512 6.6824 0" quat="0.825251 0 0 -0.564766" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" pos="3.2501 1.2134 0" quat="0.863514 0 0 -0.504325" type="mesh" mesh="obstacle_22"/>
    <geom name="obstacle_23_0" class="obstacle" pos="3.5916 1.1952 0" quat="0.282209 0 0 0.959353" type="mesh" mesh="obstacle_23_0"/>
    <geom name="obstacle_23_1" class="obstacle" pos="3.5916 1.1952 0" quat="0.282209 0 0 0.959353" type="mesh" mesh="obstacle_23_1"/>
    <geom name="obstacle_24_0" class="obstacle" pos="-2.0894 -0.5186 0" quat="0.996166 0 0 -0.087488" type="mesh" mesh="obstacle_24_0"/>
    <geom name="obstacle_24_1" class="obstacle" pos="-2.0894 -0.5186 0" quat="0.996166 0 0 -0.087488" type="mesh" mesh="obstacle_24_1"/>
    <geom name="obstacle_25_0" class="obstacle" pos="-2.4444 -5.1204 0" quat="0.874569 0 0 -0.484901" type="mesh" mesh="obstacle_25_0"/>
    <geom name="obstacle_25_1" class="obstacle" pos="-2.4444 -5.1204 0" quat="0.874569 0 0 -0.484901" type="mesh" mesh="obstacle_25_1"/>
    <geom name="obstacle_26" class="obstacle" size="0.8315 0.6296 0.3" pos="3.5517 7.6363 0.3" quat="0.461643 0 0 0.887066" type="box"/>
    <geom name="obstacle_27" class="obstacle" size="0.4285 0.3961 0.3" pos="7.4349 -2.29 0.3" quat="0.452928 0 0 0.891547" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="0.3853 0.3" pos="3.475 -8.3709 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.5112 0.4298 0.3" pos="0.69 -2.7403 0.3" quat="0.998286 0 0 -0.0585166" type="box"/>
    <geom name="obstacle_30" class="obstacle" size="0.5587 0.321 0.3" pos="5.903 -5.2864 0.3" quat="0.397 0 0 -0.917818" type="box"/>
    <geom name="obstacle_31" class="obstacle" size="1.2754 0.471 0.3" pos="7.9892 1.9202 0.3" quat="0.820935 0 0 -0.571022" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.7468 0.2618 0.3" pos="-3.8092 4.0618 0.3" quat="0.0177454 0 0 -0.999843" type="box"/>
    <geom name="obstacle_33" class="obstacle" size="0.9864 0.9583 0.3" pos="3.6236 0.7883 0.3" quat="0.77795 0 0 -0.628326" type="box"/>
    <geom name="obstacle_34" class="obstacle" size="0.5441 0.4394 0.3" pos="0.303 1.9244 0.3" quat="0.994281 0 0 0.106796" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="0.8145 0.4449 0.3" pos="-2.5235 -0.882 0.3" quat="0.854453 0 0 -0.519529" type="box"/>
    <geom name="obstacle_36" class="obstacle" size="0.5364 0.3" pos="-4.4363 -3.9285 0.3" type="cylinder"/>
    <geom name="obstacle_37" class="obstacle" size="0.6394 0.4147 0.3" pos="-2.2718 -5.0837 0.3" quat="0.747935 0 0 0.663771" type="box"/>
    <geom name="obstacle_38" class="obstacle" size="1.0941 0.5409 0.3" pos="3.9569 0.1573 0.3" quat="0.0606092 0 0 0.998162" type="box"/>
    <geom name="obstacle_39" class="obstacle" size="0.7263 0.3" pos="-4.9134 7.4288 0.3" type="cylinder"/>
    <geom name="obstacle_40" class="obstacle" size="0.6947 0.3" pos="4.6107 7.3284 0.3" type="cylinder"/>
    <geom name="obstacle_41" class="obstacle" pos="3.5739 0.0947 0" quat="0.911348 0 0 0.411637" type="mesh" mesh="obstacle_41"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
