# scripts/reproduce.py stage record: the stage is skipped while this matches its inputs
stage: gait
status: done
key: b2d3875d51c2262d5d54ef2cc7a532649bad013023bc64aabe31851874680ded
preset: small
started: '2026-12-15T14:55:07+00:00'
inputs:
  env_config:
    path: config/imitation.yaml
    sha256: db29b6c38e40b71d8d75c6a3fe32aaaf37644007f37e70d03841e89c94f2a145
  model:
    path: urdf/cassie.xml
    sha256: bfc67e1979c079b0133cc9c594f74e8d25349bc0acfc07c16f26fdeb2e7881b1
  params:
    path: config/gait/walk.yaml
    sha256: 64cb65364a09da4b32afd205c742cc308c0c40a4a86c6f7d82055f39cbd101a7
config:
  params: config/gait/walk.yaml
  model: urdf/cassie.xml
  env_config: config/imitation.yaml
binaries:
  make_gait:
    path: /work/pipe_bin/make_gait
    sha256: bd1fb0b020a415f1cf115067fbe6ba6c54b49d456d8c95c5630a17c1856d17ff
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
    with_libraries: fffa986d66c42500f3c119a3cdf63c4edcd1c07105454c74edbf8ac3a59a0a46
files:
  results/pipeline/small/gait/imitation.yaml: b59035cfe0a666ff09ca9e6844b47f535e74424d9b56478404e66ee7314009d5
commands:
- /work/pipe_bin/make_gait /work/main/config/gait/walk.yaml --model /work/main/urdf/cassie.xml --out /work/main/results/pipeline/small/gait/walk.traj
outputs:
  trajectory: results/pipeline/small/gait/walk.traj
  env_config: results/pipeline/small/gait/imitation.yaml
samples_total: 0
jobs_done:
- make_gait
wall_seconds: 0.094
finished: '2026-12-15T14:55:07+00:00'
output_sha256:
  trajectory: a71e86fef7f47afd2b942cad52e9c2b114936948afb2445f4e189db3ce45a10f
  env_config: b59035cfe0a666ff09ca9e6844b47f535e74424d9b56478404e66ee7314009d5
manifest:
  trajectory: results/pipeline/small/gait/walk.traj
  env_config: results/pipeline/small/gait/imitation.yaml
