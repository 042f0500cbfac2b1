<?xml version="1.0" encoding="UTF-8" ?>
<!--
Residual and reserve actuators for gait2354 (subject01.osim) in `fatiguesim ida ... with OpenSim conventions`:
a force-set file as OpenSim's StaticOptimization tool takes it (`force_set_files`).

What OpenSim's own gait2354_StaticOptimization_Actuators.xml (opensim-models, the Gait2354
example) holds: the pelvis residuals FX, FY, FZ as PointActuators and MX, MY, MZ as
TorqueActuators on the pelvis, and reserve CoordinateActuators on the joint coordinates. That file
is not copied here and its numbers were not at hand when this one was written: every value below
is this project's own choice, written for this reader, which takes CoordinateActuators only.

- Residuals: one CoordinateActuator per pelvis coordinate. FX, FY, FZ act on pelvis_tx, ty, tz:
  forces [N] along ground X, Y, Z at the pelvis origin (the pelvis translations are along the
  ground axes). MZ, MX, MY act on pelvis_tilt, list, rotation: generalised torques [N m] about the
  pelvis joint's body-fixed Z-X-Y rotation axes, not the ground axes a TorqueActuator would use.
  Optimal force 100 (N or N m per unit control), control unbounded. No muscle spans the pelvis
  joint, so the residuals are what the motion and the ground reactions leave over whatever their
  optimal force; 100 keeps their controls near 1, in scale with the activations (with 1 their
  controls of ~100 dominate the optimizer's scaling and its answers near the activation bounds
  lose accuracy).
- Reserves: one CoordinateActuator per joint coordinate (hips, knees, ankles, subtalar, mtp,
  lumbar), optimal force 1 N m, control unbounded. With OpenSim's cost sum a^2 a reserve torque
  tau costs tau^2, far more than the muscles' share of a moment of tens of N m, so the reserves
  take only what the muscles cannot (the subtalar joints' small moments at heel strike).
-->
<OpenSimDocument Version="40000">
	<ForceSet name="gait2354_so_actuators">
		<objects>
			<CoordinateActuator name="MZ">
				<coordinate>pelvis_tilt</coordinate>
				<optimal_force>100</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="MX">
				<coordinate>pelvis_list</coordinate>
				<optimal_force>100</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="MY">
				<coordinate>pelvis_rotation</coordinate>
				<optimal_force>100</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="FX">
				<coordinate>pelvis_tx</coordinate>
				<optimal_force>100</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="FY">
				<coordinate>pelvis_ty</coordinate>
				<optimal_force>100</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="FZ">
				<coordinate>pelvis_tz</coordinate>
				<optimal_force>100</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="hip_flexion_r_reserve">
				<coordinate>hip_flexion_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="hip_adduction_r_reserve">
				<coordinate>hip_adduction_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="hip_rotation_r_reserve">
				<coordinate>hip_rotation_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="knee_angle_r_reserve">
				<coordinate>knee_angle_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="ankle_angle_r_reserve">
				<coordinate>ankle_angle_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="subtalar_angle_r_reserve">
				<coordinate>subtalar_angle_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="mtp_angle_r_reserve">
				<coordinate>mtp_angle_r</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="hip_flexion_l_reserve">
				<coordinate>hip_flexion_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="hip_adduction_l_reserve">
				<coordinate>hip_adduction_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="hip_rotation_l_reserve">
				<coordinate>hip_rotation_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="knee_angle_l_reserve">
				<coordinate>knee_angle_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="ankle_angle_l_reserve">
				<coordinate>ankle_angle_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="subtalar_angle_l_reserve">
				<coordinate>subtalar_angle_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="mtp_angle_l_reserve">
				<coordinate>mtp_angle_l</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="lumbar_extension_reserve">
				<coordinate>lumbar_extension</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="lumbar_bending_reserve">
				<coordinate>lumbar_bending</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
			<CoordinateActuator name="lumbar_rotation_reserve">
				<coordinate>lumbar_rotation</coordinate>
				<optimal_force>1</optimal_force>
				<min_control>-Inf</min_control>
				<max_control>Inf</max_control>
			</CoordinateActuator>
		</objects>
	</ForceSet>
</OpenSimDocument>
