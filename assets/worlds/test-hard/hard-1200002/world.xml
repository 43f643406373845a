<mujoco model="hard-1200002">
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
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_18" content_type="model/stl" file="obstacle_18.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_23_0" content_type="model/stl" file="obstacle_23_0.stl"/>
    <mesh name="obstacle_23_1" content_type="model/stl" file="obstacle_23_1.stl"/>
    <mesh name="obstacle_23_2" content_type="model/stl" file="obstacle_23_2.stl"/>
    <mesh name="obstacle_29" content_type="model/stl" file="obstacle_29.stl"/>
    <mesh name="obstacle_33_0" content_type="model/stl" file="obstacle_33_0.stl"/>
    <mesh name="obstacle_33_1" content_type="model/stl" file="obstacle_33_1.stl"/>
    <mesh name="obstacle_33_2" content_type="model/stl" file="obstacle_33_2.stl"/>
    <mesh name="obstacle_34" content_type="model/stl" file="obstacle_34.stl"/>
    <mesh name="obstacle_35" content_type="model/stl" file="obstacle_35.stl"/>
    <mesh name="obstacle_39" content_type="model/stl" file="obstacle_39.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="3.0388 0.075 0.3" pos="4.5745 5.8772 0.3" quat="0.136073 0 0 0.990699" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="0.7717 0.075 0.3" pos="9.2347 4.5722 0.3" quat="0.136073 0 0 0.990699" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.3078 0.075 0.3" pos="2.9245 0.9035 0.3" quat="0.665636 0 0 -0.746276" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.3078 0.075 0.3" pos="1.5308 1.0631 0.3" quat="0.665636 0 0 -0.746276" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="3.4702 0.075 0.3" pos="3.1962 2.7903 0.3" quat="0.0215447 0 0 -0.999768" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="0.9431 0.075 0.3" pos="9.0525 3.0429 0.3" quat="0.0215447 0 0 -0.999768" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="1.0846 0.4472 0.3" pos="-0.9212 -5.935 0.3" quat="0.980629 0 0 -0.195875" type="box"/>
    <geom name="obstacle_7_0" class="obstacle" pos="8.6072 6.7221 0" quat="0.796054 0 0 -0.605226" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="8.6072 6.7221 0" quat="0.796054 0 0 -0.605226" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_8" class="obstacle" size="0.9505 0.3" pos="-1.0905 6.1283 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.6261 0.3" pos="-1.018 -2.9516 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.862 0.3486 0.3" pos="5.9276 2.4079 0.3" quat="0.938943 0 0 -0.344072" type="box"/>
    <geom name="obstacle_11" class="obstacle" size="0.8139 0.4669 0.3" pos="5.5518 2.223 0.3" quat="0.693472 0 0 0.720484" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.7245 0.3" pos="-2.6103 6.2165 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.8825 0.2856 0.3" pos="6.0941 5.8109 0.3" quat="0.308624 0 0 -0.951184" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.7467 0.745 0.3" pos="-1.6255 5.6563 0.3" quat="0.457335 0 0 0.889294" type="box"/>
    <geom name="obstacle_15" class="obstacle" size="0.5249 0.3795 0.3" pos="-7.7228 7.4134 0.3" quat="0.984952 0 0 -0.172828" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.3852 0.1663 0.3" pos="8.5217 -4.4745 0.3" quat="0.951752 0 0 -0.306868" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.7515 0.7496 0.3" pos="-7.4087 3.0472 0.3" quat="0.80048 0 0 -0.599359" type="box"/>
    <geom name="obstacle_18" class="obstacle" pos="8.1514 2.6337 0" quat="0.560423 0 0 -0.828207" type="mesh" mesh="obstacle_18"/>
    <geom name="obstacle_19_0" class="obstacle" pos="6.1566 5.101 0" quat="0.0798114 0 0 -0.99681" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="6.1566 5.101 0" quat="0.0798114 0 0 -0.99681" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_20" class="obstacle" size="0.9245 0.3" pos="-5.2138 -1.3964 0.3" type="cylinder"/>
    <geom name="obstacle_21" class="obstacle" size="0.5313 0.5056 0.3" pos="4.9282 7.663 0.3" quat="0.675835 0 0 0.737053" type="box"/>
    <geom name="obstacle_22" class="obstacle" size="0.3169 0.2005 0.3" pos="8.2529 3.247 0.3" quat="0.911944 0 0 -0.410316" type="box"/>
    <geom name="obstacle_23_0" class="obstacle" pos="-4.7147 8.4133 0" quat="0.910233 0 0 0.414097" type="mesh" mesh="obstacle_23_0"/>
    <geom name="obstacle_23_1" class="obstacle" pos="-4.7147 8.4133 0" quat="0.910233 0 0 0.414097" type="mesh" mesh="obstacle_23_1"/>
    <geom name="obstacle_23_2" class="obstacle" pos="-4.7147 8.4133 0" quat="0.910233 0 0 0.414097" type="mesh" mesh="obstacle_23_2"/>
    <geom name="obstacle_24" class="obstacle" size="0.7269 0.2889 0.3" pos="5.9896 2.6871 0.3" quat="0.986237 0 0 -0.165337" type="box"/>
    <geom name="obstacle_25" class="obstacle" size="0.3462 0.2562 0.3" pos="7.6767 1.002 0.3" quat="0.574462 0 0 -0.818531" type="box"/>
    <geom name="obstacle_26" class="obstacle" size="0.5912 0.2935 0.3" pos="7.2338 -7.503 0.3" quat="0.983083 0 0 0.18316" type="box"/>
    <geom name="obstacle_27" class="obstacle" size="0.3834 0.3" pos="8.4375 6.6064 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" size="0.3717 0.3226 0.3" pos="-6.8613 2.2339 0.3" quat="0.988816 0 0 -0.149141" type="box"/>
    <geom name="obstacle_29" class="obstacle" pos="3.1297 -4.7056 0" quat="0.261809 0 0 -0.96512" type="mesh" mesh="obstacle_29"/>
    <geom name="obstacle_30" class="obstacle" size="0.7673 0.2652 0.3" pos="4.4853 -7.6162 0.3" quat="0.132753 0 0 0.991149" type="box"/>
    <geom name="obstacle_31" class="obstacle" size="0.3677 0.3039 0.3" pos="8.1804 3.0347 0.3" quat="0.706398 0 0 -0.707815" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.4703 0.2885 0.3" pos="6.47 -5.2283 0.3" quat="0.963262 0 0 -0.268562" type="box"/>
    <geom name="obstacle_33_0" class="obstacle" pos="6.2529 5.4656 0" quat="0.993984 0 0 0.10953" type="mesh" mesh="obstacle_33_0"/>
    <geom name="obstacle_33_1" class="obstacle" pos="6.2529 5.4656 0" quat="0.993984 0 0 0.10953" type="mesh" mesh="obstacle_33_1"/>
    <geom name="obstacle_33_2" class="obstacle" pos="6.2529 5.4656 0" quat="0.993984 0 0 0.10953" type="mesh" mesh="obstacle_33_2"/>
    <geom name="obstacle_34" class="obstacle" pos="3.2239 -3.8853 0" quat="0.742333 0 0 -0.670031" type="mesh" mesh="obstacle_34"/>
    <geom name="obstacle_35" class="obstacle" pos="6.3786 5.8351 0" quat="0.590192 0 0 -0.807263" type="mesh" mesh="obstacle_35"/>
    <geom name="obstacle_36" class="obstacle" size="0.8041 0.6806 0.3" pos="-5.1269 -5.6753 0.3" quat="0.99187 0 0 0.127254" type="box"/>
    <geom name="obstacle_37" class="obstacle" size="0.8886 0.6604 0.3" pos="2.4495 -0.6728 0.3" quat="0.963944 0 0 -0.266105" type="box"/>
    <geom name="obstacle_38" class="obstacle" size="0.7783 0.2858 0.3" pos="-5.9336 -2.5173 0.3" quat="0.454398 0 0 -0.890799" type="box"/>
    <geom name="obstacle_39" class="obstacle" pos="-5.5857 -2.4795 0" quat="0.676092 0 0 -0.736817" type="mesh" mesh="obstacle_39"/>
    <geom name="obstacle_40" class="obstacle" size="0.5223 0.3" pos="-3.3804 2.8273 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
