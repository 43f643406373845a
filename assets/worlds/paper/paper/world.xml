<mujoco model="paper">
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
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_15" content_type="model/stl" file="obstacle_15.stl"/>
    <mesh name="obstacle_16" content_type="model/stl" file="obstacle_16.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
    <mesh name="obstacle_19" content_type="model/stl" file="obstacle_19.stl"/>
    <mesh name="obstacle_21_0" content_type="model/stl" file="obstacle_21_0.stl"/>
    <mesh name="obstacle_21_1" content_type="model/stl" file="obstacle_21_1.stl"/>
    <mesh name="obstacle_25" content_type="model/stl" file="obstacle_25.stl"/>
    <mesh name="obstacle_29" content_type="model/stl" file="obstacle_29.stl"/>
    <mesh name="obstacle_30" content_type="model/stl" file="obstacle_30.stl"/>
    <mesh name="obstacle_31" content_type="model/stl" file="obstacle_31.stl"/>
    <mesh name="obstacle_43_0" content_type="model/stl" file="obstacle_43_0.stl"/>
    <mesh name="obstacle_43_1" content_type="model/stl" file="obstacle_43_1.stl"/>
    <mesh name="obstacle_43_2" content_type="model/stl" file="obstacle_43_2.stl"/>
    <mesh name="obstacle_45_0" content_type="model/stl" file="obstacle_45_0.stl"/>
    <mesh name="obstacle_45_1" content_type="model/stl" file="obstacle_45_1.stl"/>
    <mesh name="obstacle_49_0" content_type="model/stl" file="obstacle_49_0.stl"/>
    <mesh name="obstacle_49_1" content_type="model/stl" file="obstacle_49_1.stl"/>
    <mesh name="obstacle_51" content_type="model/stl" file="obstacle_51.stl"/>
    <mesh name="obstacle_53_0" content_type="model/stl" file="obstacle_53_0.stl"/>
    <mesh name="obstacle_53_1" content_type="model/stl" file="obstacle_53_1.stl"/>
    <mesh name="obstacle_58_0" content_type="model/stl" file="obstacle_58_0.stl"/>
    <mesh name="obstacle_58_1" content_type="model/stl" file="obstacle_58_1.stl"/>
    <mesh name="obstacle_61_0" content_type="model/stl" file="obstacle_61_0.stl"/>
    <mesh name="obstacle_61_1" content_type="model/stl" file="obstacle_61_1.stl"/>
    <mesh name="obstacle_61_2" content_type="model/stl" file="obstacle_61_2.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="15.15 15.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="15.15 0.075 0.3" pos="0 -15.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 15.15 0.3" pos="15.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="15.15 0.075 0.3" pos="0 15.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 15.15 0.3" pos="-15.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="3.669 0.075 0.3" pos="-1.6018 -5.9202 0.3" quat="0.989053 0 0 0.147559" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="3.669 0.075 0.3" pos="-1.2175 -7.1798 0.3" quat="0.989053 0 0 0.147559" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="4.3792 0.075 0.3" pos="3.0866 1.5119 0.3" quat="0.681051 0 0 0.732236" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="3.3396 0.075 0.3" pos="3.7269 -7.3195 0.3" quat="0.681051 0 0 0.732236" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="2.7128 0.075 0.3" pos="7.8269 -0.7325 0.3" quat="0.621806 0 0 -0.783171" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="2.7128 0.075 0.3" pos="6.6967 -0.4694 0.3" quat="0.621806 0 0 -0.783171" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="0.7216 0.3" pos="-6.9239 -8.4573 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" pos="-2.0957 -11.3573 0" quat="0.981491 0 0 0.19151" type="mesh" mesh="obstacle_7"/>
    <geom name="obstacle_8" class="obstacle" size="0.8122 0.25 0.3" pos="-0.5573 -6.1645 0.3" quat="0.555568 0 0 0.831471" type="box"/>
    <geom name="obstacle_9" class="obstacle" size="0.7946 0.3" pos="-8.0783 -7.6438 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" pos="-5.3058 -12.7369 0" quat="0.949487 0 0 -0.313807" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" size="0.8274 0.3" pos="-9.1991 -3.2509 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.8272 0.4836 0.3" pos="10.2442 -5.0027 0.3" quat="0.0268431 0 0 0.99964" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.5493 0.3" pos="-3.2698 -8.2246 0.3" type="cylinder"/>
    <geom name="obstacle_14" class="obstacle" pos="-11.7797 -4.6496 0" quat="0.828597 0 0 -0.559846" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" pos="8.1904 6.5329 0" quat="0.769333 0 0 -0.638848" type="mesh" mesh="obstacle_15"/>
    <geom name="obstacle_16" class="obstacle" pos="13.3076 4.1943 0" quat="0.999966 0 0 -0.00824991" type="mesh" mesh="obstacle_16"/>
    <geom name="obstacle_17" class="obstacle" size="0.891 0.433 0.3" pos="-7.434 -8.3893 0.3" quat="0.955882 0 0 -0.293752" type="box"/>
    <geom name="obstacle_18_0" class="obstacle" pos="-10.2647 -13.0395 0" quat="0.928386 0 0 0.371617" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="-10.2647 -13.0395 0" quat="0.928386 0 0 0.371617" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_19" class="obstacle" pos="-6.7195 2.9429 0" quat="0.882545 0 0 0.470229" type="mesh" mesh="obstacle_19"/>
    <geom name="obstacle_20" class="obstacle" size="0.5138 0.3" pos="-5.689 -3.2771 0.3" type="cylinder"/>
    <geom name="obstacle_21_0" class="obstacle" pos="6.1175 -5.6968 0" quat="0.42901 0 0 -0.9033" type="mesh" mesh="obstacle_21_0"/>
    <geom name="obstacle_21_1" class="obstacle" pos="6.1175 -5.6968 0" quat="0.42901 0 0 -0.9033" type="mesh" mesh="obstacle_21_1"/>
    <geom name="obstacle_22" class="obstacle" size="0.6509 0.54 0.3" pos="-12.0499 8.3824 0.3" quat="0.201948 0 0 -0.979396" type="box"/>
    <geom name="obstacle_23" class="obstacle" size="0.35 0.3396 0.3" pos="-7.8763 -7.9628 0.3" quat="0.985728 0 0 -0.168345" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="0.3009 0.3" pos="-8.9758 5.7643 0.3" type="cylinder"/>
    <geom name="obstacle_25" class="obstacle" pos="3.1151 -3.5123 0" quat="0.266969 0 0 -0.963705" type="mesh" mesh="obstacle_25"/>
    <geom name="obstacle_26" class="obstacle" size="0.8199 0.3" pos="1.2117 -9.2678 0.3" type="cylinder"/>
    <geom name="obstacle_27" class="obstacle" size="1.2413 0.6387 0.3" pos="-6.0844 10.783 0.3" quat="0.951368 0 0 0.308057" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="0.3804 0.3" pos="-7.3315 -8.1229 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" pos="-12.1183 0.695 0" quat="0.202829 0 0 -0.979214" type="mesh" mesh="obstacle_29"/>
    <geom name="obstacle_30" class="obstacle" pos="6.4171 -2.38 0" quat="0.573028 0 0 0.819536" type="mesh" mesh="obstacle_30"/>
    <geom name="obstacle_31" class="obstacle" pos="4.0582 -4.5568 0" quat="0.482141 0 0 0.876094" type="mesh" mesh="obstacle_31"/>
    <geom name="obstacle_32" class="obstacle" size="0.8669 0.3" pos="-7.6195 -9.2181 0.3" type="cylinder"/>
    <geom name="obstacle_33" class="obstacle" size="1.1781 0.6714 0.3" pos="11.8726 9.6738 0.3" quat="0.387295 0 0 -0.921956" type="box"/>
    <geom name="obstacle_34" class="obstacle" size="0.4668 0.3" pos="6.3945 10.3555 0.3" type="cylinder"/>
    <geom name="obstacle_35" class="obstacle" size="0.612 0.3" pos="0.2378 -0.8624 0.3" type="cylinder"/>
    <geom name="obstacle_36" class="obstacle" size="0.7063 0.3" pos="-13.0067 3.3723 0.3" type="cylinder"/>
    <geom name="obstacle_37" class="obstacle" size="0.6524 0.3" pos="1.8418 -10.389 0.3" type="cylinder"/>
    <geom name="obstacle_38" class="obstacle" size="0.4242 0.3" pos="-3.6012 -8.2486 0.3" type="cylinder"/>
    <geom name="obstacle_39" class="obstacle" size="0.4777 0.3" pos="-3.8161 0.6776 0.3" type="cylinder"/>
    <geom name="obstacle_40" class="obstacle" size="0.7834 0.3" pos="-1.973 9.7175 0.3" type="cylinder"/>
    <geom name="obstacle_41" class="obstacle" size="0.702 0.3" pos="-5.4855 6.1643 0.3" type="cylinder"/>
    <geom name="obstacle_42" class="obstacle" size="0.6956 0.3" pos="-0.7836 -6.4553 0.3" type="cylinder"/>
    <geom name="obstacle_43_0" class="obstacle" pos="-3.1349 7.916 0" quat="0.933909 0 0 -0.35751" type="mesh" mesh="obstacle_43_0"/>
    <geom name="obstacle_43_1" class="obstacle" pos="-3.1349 7.916 0" quat="0.933909 0 0 -0.35751" type="mesh" mesh="obstacle_43_1"/>
    <geom name="obstacle_43_2" class="obstacle" pos="-3.1349 7.916 0" quat="0.933909 0 0 -0.35751" type="mesh" mesh="obstacle_43_2"/>
    <geom name="obstacle_44" class="obstacle" size="0.649 0.3" pos="-9.5139 11.312 0.3" type="cylinder"/>
    <geom name="obstacle_45_0" class="obstacle" pos="-11.9448 -8.8165 0" quat="0.965731 0 0 -0.259544" type="mesh" mesh="obstacle_45_0"/>
    <geom name="obstacle_45_1" class="obstacle" pos="-11.9448 -8.8165 0" quat="0.965731 0 0 -0.259544" type="mesh" mesh="obstacle_45_1"/>
    <geom name="obstacle_46" class="obstacle" size="0.9512 0.2884 0.3" pos="-2.9302 -5.7011 0.3" quat="0.885861 0 0 0.463951" type="box"/>
    <geom name="obstacle_47" class="obstacle" size="0.5472 0.3" pos="10.9196 2.3524 0.3" type="cylinder"/>
    <geom name="obstacle_48" class="obstacle" size="0.301 0.1809 0.3" pos="11.1648 2.8471 0.3" quat="0.995323 0 0 0.0965991" type="box"/>
    <geom name="obstacle_49_0" class="obstacle" pos="-13.1966 10.532 0" quat="0.157241 0 0 -0.98756" type="mesh" mesh="obstacle_49_0"/>
    <geom name="obstacle_49_1" class="obstacle" pos="-13.1966 10.532 0" quat="0.157241 0 0 -0.98756" type="mesh" mesh="obstacle_49_1"/>
    <geom name="obstacle_50" class="obstacle" size="0.2496 0.3" pos="0.2331 4.8905 0.3" type="cylinder"/>
    <geom name="obstacle_51" class="obstacle" pos="9.2289 7.5299 0" quat="0.425257 0 0 0.905072" type="mesh" mesh="obstacle_51"/>
    <geom name="obstacle_52" class="obstacle" size="0.72 0.5284 0.3" pos="-3.7399 -7.1751 0.3" quat="0.653195 0 0 -0.75719" type="box"/>
    <geom name="obstacle_53_0" class="obstacle" pos="-0.6733 -7.2068 0" quat="0.926177 0 0 0.377088" type="mesh" mesh="obstacle_53_0"/>
    <geom name="obstacle_53_1" class="obstacle" pos="-0.6733 -7.2068 0" quat="0.926177 0 0 0.377088" type="mesh" mesh="obstacle_53_1"/>
    <geom name="obstacle_54" class="obstacle" size="0.783 0.6844 0.3" pos="-7.0399 -7.7198 0.3" quat="0.948999 0 0 -0.315278" type="box"/>
    <geom name="obstacle_55" class="obstacle" size="0.5378 0.3" pos="-3.9932 -6.2294 0.3" type="cylinder"/>
    <geom name="obstacle_56" class="obstacle" size="0.6454 0.379 0.3" pos="-13.3119 1.2052 0.3" quat="0.0490766 0 0 0.998795" type="box"/>
    <geom name="obstacle_57" class="obstacle" size="0.7146 0.388 0.3" pos="12.6484 -12.4039 0.3" quat="0.737321 0 0 0.675542" type="box"/>
    <geom name="obstacle_58_0" class="obstacle" pos="10.2909 -10.7331 0" quat="0.806907 0 0 -0.590679" type="mesh" mesh="obstacle_58_0"/>
    <geom name="obstacle_58_1" class="obstacle" pos="10.2909 -10.7331 0" quat="0.806907 0 0 -0.590679" type="mesh" mesh="obstacle_58_1"/>
    <geom name="obstacle_59" class="obstacle" size="0.9457 0.3464 0.3" pos="7.8973 0.4828 0.3" quat="0.21222 0 0 -0.977222" type="box"/>
    <geom name="obstacle_60" class="obstacle" size="0.3417 0.1727 0.3" pos="-11.7514 -4.3872 0.3" quat="0.208799 0 0 -0.977959" type="box"/>
    <geom name="obstacle_61_0" class="obstacle" pos="1.7987 -6.3843 0" quat="0.826435 0 0 0.563032" type="mesh" mesh="obstacle_61_0"/>
    <geom name="obstacle_61_1" class="obstacle" pos="1.7987 -6.3843 0" quat="0.826435 0 0 0.563032" type="mesh" mesh="obstacle_61_1"/>
    <geom name="obstacle_61_2" class="obstacle" pos="1.7987 -6.3843 0" quat="0.826435 0 0 0.563032" type="mesh" mesh="obstacle_61_2"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
