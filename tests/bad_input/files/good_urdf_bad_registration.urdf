<?xml version="1.0"?>
<robot name="bad">
    <!-- Calibrated by kinegen: 30 pose measurements from /work/main/tests/bad_input/files/good_urdf_poses.csv, method lm, loss none, residual RMS 0.000521 -> 0.0002075 m. The identified errors are folded into the origins of the chain's joints. -->
    <kinegen base="base" tip="tip_calibrated" nominal_hash="763286a0855787b4"/>
    <link name="base"/>
    <link name="l1"/>
    <link name="tip"/>
    <joint name="j1" type="revolute">
        <parent link="base"/>
        <child link="l1"/>
        <origin xyz="-1.0790448058936528e-05 0.00014224293244829381 0.099999971161969459" rpy="-0.00069825261087433095 -0.00029867029437479246 1.0427366141838067e-07"/>
        <axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
    <joint name="j2" type="revolute">
        <parent link="l1"/>
        <child link="tip"/>
        <origin xyz="0.00037413090357459305 0.0002012719012651602 0.099999543737813085" rpy="-0.0021291662259790623 0.0021428739577159933 -2.2812691634131875e-06"/>
        <axis xyz="0 0 1"/>
        <limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
    <link name="tip_calibrated"/>
    <joint name="tip_calibrated_joint" type="fixed">
        <origin xyz="-0.00017808423758190387 -1.9589761698472174e-05 0.00015308362697547616" rpy="-0.0017426147087948091 -0.00081361713410622221 -0.0083411895070120423"/>
        <parent link="tip"/>
        <child link="tip_calibrated"/>
    </joint>
    <kinegen_registration mount_a="0.001 0 0" mount_b="0 0 0 0 0 0"/>
</robot>
