# Spearman rank correlation of the feature rankings (analyse_reward ranking.csv, by mean |Integrated Gradients attribution|) between the seeds' r_theta
seeds:
- 0
- 1
- 2
levels:
  dimension:
    features: 45
    pairs:
      0-1: 0.6990777338603426
      0-2: 0.5346508563899868
      1-2: 0.5787878787878787
    mean: 0.6041721563460692
    ci95: 0.21142171618548164
    min: 0.5346508563899868
    top5:
      '0':
      - leg_pitch.right
      - com_to_feet_center.sagittal
      - state.right_shin
      - pelvis_pitch
      - foot_pitch.left
      '1':
      - leg_pitch.right
      - com_to_feet_center.sagittal
      - com_to_feet_center.vertical
      - pelvis_pitch
      - state.right_shin
      '2':
      - leg_pitch.left
      - leg_pitch.right
      - pelvis_pitch
      - com_to_feet_center.sagittal
      - hip_yaw.left
  group:
    features: 12
    pairs:
      0-1: 0.9300699300699301
      0-2: 0.9300699300699301
      1-2: 0.9230769230769231
    mean: 0.9277389277389277
    ci95: 0.010030303030303011
    min: 0.9230769230769231
    top5:
      '0':
      - com_to_feet_center
      - state
      - leg_pitch
      - pelvis_pitch
      - foot_force
      '1':
      - state
      - com_to_feet_center
      - leg_pitch
      - pelvis_pitch
      - foot_force
      '2':
      - com_to_feet_center
      - state
      - leg_pitch
      - pelvis_pitch
      - foot_force
