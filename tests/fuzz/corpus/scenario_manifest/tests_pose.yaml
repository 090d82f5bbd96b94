# Manifest for the bridge tests: CAVs are v1 and v3 by id.
name: bridge_pose
sumocfg: scenario.sumocfg
step_length_s: 0.1
duration_steps: 200
seed: 1
cavs: {mode: ids, ids: [v1, v3]}
