# scripts/reproduce.py stage record: the stage is skipped while this matches its inputs
stage: irl_eval
status: done
key: f52be91cd7bf8efabb403c1b1cdba246d0eb223d0aa74116bd7bc42dd1d50b16
preset: small
started: '2026-12-15T16:55:36+00:00'
inputs:
  env_config:
    path: results/pipeline/small/gait/imitation.yaml
    sha256: b59035cfe0a666ff09ca9e6844b47f535e74424d9b56478404e66ee7314009d5
  expert_policy:
    path: results/pipeline/small/expert/s0/policy_mlp.yaml
    sha256: ffda028d5fa8fc42ddb4920def6e013adffcdadb4e1b03dcf9072ee8ce6bea82
  policy_s0:
    path: results/pipeline/small/ipmd/s0/policy_mlp.yaml
    sha256: 44a9f0036ae307e1e559af904af5597a555d2a36697351d7f1e1ca811ac42f8f
  policy_s1:
    path: results/pipeline/small/ipmd/s1/policy_mlp.yaml
    sha256: eb56a33fe2f427a72e771621370058b6b6595ec42bdc057a3f6f2b8e9be618cc
  policy_s2:
    path: results/pipeline/small/ipmd/s2/policy_mlp.yaml
    sha256: 3856eca28948bebd91ad2d9549ac21fc95327b9f35845244b86837c2d3525fee
  sim_config:
    path: config/sim.yaml
    sha256: f630097c4dfc50ee6d10696f146808c9f897f7792ec93d1851f879bba85d71f0
  sim_model:
    path: urdf/scene.xml
    sha256: ef2e3659abe0119af4681475d66678fbced895714aa87ed18d5405082d1f5b2c
  trajectory:
    path: results/pipeline/small/gait/walk.traj
    sha256: a71e86fef7f47afd2b942cad52e9c2b114936948afb2445f4e189db3ce45a10f
config:
  episodes: 10
  seed: 20000
  seeds:
  - 0
  - 1
  - 2
  expert_seed: 0
binaries:
  eval_imitation:
    path: /work/pipe_bin/eval_imitation
    sha256: e8c34854245cd2ae2857a3e9a60665193173045ea98246eda0b652bcdaaebf6a
    libraries:
      libc.so.6: 6b4a45352fd0c540a9c7c718f35ce8c8e46a4e482f9d3885a910c32d1a0e1421
      libccd.so.2: 812a6e629b58557c229a73c1c98d31d4fe9ef2324a12d219ad6cf0ef105154b9
      libconsole_bridge.so.1.0: 5e0f5a3bafca3acb1662fc4787c45183f7c40cad9b910381be43a41c3e88bf81
      libgcc_s.so.1: 2bd1552c47799ef67e701e81d4383061fd76059868e446e63560f0dd0d5ec14e
      liblodepng.so.0: 89fedb3ce19edfaf5a814c95077dfc6307dd432f1269b8a051592585a97181d6
      libm.so.6: 7f2ca87f652f56b094462474b076749e90e689d0ecb9cb63c7679820b271b4e7
      libmujoco.so.2.2.2: 8e561b7bb70b34f8a61e2d66c1ab2560fe5ad7ea064b5442fc3f024b3659d210
      libqhull_r.so.8.0: 96619e151ec9b30ed48aa39be7fe65ecd289dca35a2cd282472f71ad54fb7918
      libstdc++.so.6: e7848e32af4932840ba775169041759a2a8dd5a008af360e5c55bce506eebcf4
      libtinyxml.so.2.6.2: 39a3edcf7e51f56f9bac6c09f00f5bc95448ed30b8b3735c98b546697a1437d5
      libtinyxml2.so.9: 3ecbd64445cefbc318132c1b2f4d44e10b3887a357241b08dcbab695931caa7c
      liburdfdom_model.so.3.0: dce62dca7c5128a12cff84a6394a79c10771585433e34ac80d3ce9aa3816a099
      liburdfdom_world.so.3.0: eaaeb91d01516362dd168e3db7b395f186fca3aef9884debeb854c8de8f85065
      libyaml-cpp.so.0.7: 5304502b90c821cf58a1bc19385221093d42b97c9447cd97a6041a72e9756e0c
      libz.so.1: 7e2a72b4c4b38c61e6962de6e3f4a5e9ae692e732c68deead10a7ce2135a7f68
      libcassie_irl_core.so: 79fc823277f00adeeadf9476669d2e733927f7fda71fe08b142a7800e7322b8f
    with_libraries: 2572cac0f66d391f212d3a21a115080751546702652ffc7591d590b8d9154594
files: {}
commands:
- /work/pipe_bin/eval_imitation /work/main/results/pipeline/small/ipmd/s0/policy_mlp.yaml --env /work/main/results/pipeline/small/gait/imitation.yaml
  --episodes 10 --seed 20000 --out /work/main/results/pipeline/small/irl_eval/s0.yaml
- /work/pipe_bin/eval_imitation /work/main/results/pipeline/small/ipmd/s1/policy_mlp.yaml --env /work/main/results/pipeline/small/gait/imitation.yaml
  --episodes 10 --seed 20000 --out /work/main/results/pipeline/small/irl_eval/s1.yaml
- /work/pipe_bin/eval_imitation /work/main/results/pipeline/small/ipmd/s2/policy_mlp.yaml --env /work/main/results/pipeline/small/gait/imitation.yaml
  --episodes 10 --seed 20000 --out /work/main/results/pipeline/small/irl_eval/s2.yaml
- /work/pipe_bin/eval_imitation /work/main/results/pipeline/small/expert/s0/policy_mlp.yaml --env /work/main/results/pipeline/small/gait/imitation.yaml
  --episodes 10 --seed 20000 --out /work/main/results/pipeline/small/irl_eval/expert.yaml
outputs:
  eval_s0: results/pipeline/small/irl_eval/s0.yaml
  eval_s1: results/pipeline/small/irl_eval/s1.yaml
  eval_s2: results/pipeline/small/irl_eval/s2.yaml
  eval_expert: results/pipeline/small/irl_eval/expert.yaml
  ratio: results/pipeline/small/irl_eval/ratio.yaml
samples_total: 0
jobs_done:
- eval_s0
- eval_s1
- eval_s2
- eval_expert
- ratio
wall_seconds: 15.647
exit_status:
  eval_s0: 2
  eval_s1: 2
  eval_s2: 2
finished: '2026-12-15T16:55:52+00:00'
output_sha256:
  eval_s0: b542541f7f5ea1b85ba2062f8561d75ff1c90642a9ebd3bb2180191d470bd635
  eval_s1: a1104666078d1428ac2eda96c0cb085268bb3616da3117b6cd30cd252936b1e5
  eval_s2: 999788b3d480b264d29e6fd5cf7fd13111c6533dc42c424b860c60a3ae474bc3
  eval_expert: df23aa4793a8d1539ac071b76c284ab5c00c5f368fde775bbf5e8a7c68b05c9e
  ratio: 9614c57414e437cabc9db929e456af399736ce012856d29330e8b0539bc84ad1
manifest:
  episodes: 10
  expert_seed: 0
  expert_eval: results/pipeline/small/irl_eval/expert.yaml
  ratio:
    per_seed:
      '0': 0.46699386822072064
      '1': 0.19807008166911827
      '2': 0.21041054070304757
    mean: 0.29182483019762884
    ci95: 0.37718779852895906
  ratio_file: results/pipeline/small/irl_eval/ratio.yaml
  seeds:
    '0':
      eval: results/pipeline/small/irl_eval/s0.yaml
      meets_bar: false
      mean_episodic_return: 135.1766141547246
      mean_step_reward: 0.6780393794350992
    '1':
      eval: results/pipeline/small/irl_eval/s1.yaml
      meets_bar: false
      mean_episodic_return: 57.33360720001248
      mean_step_reward: 0.66240816722796
    '2':
      eval: results/pipeline/small/irl_eval/s2.yaml
      meets_bar: false
      mean_episodic_return: 60.90569150955039
      mean_step_reward: 0.6716289169861946
