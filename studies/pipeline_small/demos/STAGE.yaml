# scripts/reproduce.py stage record: the stage is skipped while this matches its inputs
stage: demos
status: done
key: 951f951cc63c82fb8e5a73cc8088b81969e291d110dcae8e13bda580d224d114
preset: small
started: '2026-12-15T15:50:39+00:00'
inputs:
  env_config:
    path: results/pipeline/small/gait/imitation.yaml
    sha256: b59035cfe0a666ff09ca9e6844b47f535e74424d9b56478404e66ee7314009d5
  expert_eval:
    path: results/pipeline/small/expert_eval/s0.yaml
    sha256: df23aa4793a8d1539ac071b76c284ab5c00c5f368fde775bbf5e8a7c68b05c9e
  launch_demonstrations:
    path: launch/demonstrations.launch
    sha256: 5f531c90d16bc72e66513acb52fef34bd151dbebb02ed451af896d658302564b
  launch_graph:
    path: launch/graph.launch
    sha256: 4315cb73f55ae4c0ee66bf30c98649eab94bf689b3b55698ea8f02e42ff46d7c
  policy:
    path: results/pipeline/small/expert/s0/policy_mlp.yaml
    sha256: ffda028d5fa8fc42ddb4920def6e013adffcdadb4e1b03dcf9072ee8ce6bea82
  policy_config:
    path: config/policy.yaml
    sha256: 4646edd436b10f95c1715467752ed6efaa17cf91a29e2ce553d9972384c63ace
  sim_bridge_config:
    path: config/sim_bridge.yaml
    sha256: 14acfedabbf0649f5dac722fcb410619227ea4f95c4676954bdf881c0d2531a8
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
  expert_seed: 0
  expert_seed_choice: best
  episodes: 10
  episode_steps: 400
  timeout_s: 600.0
  action_scale: 0.25
binaries:
  sim_bridge:
    path: /work/pipe_bin/sim_bridge
    sha256: 41de14d8ac46e3a4c639bff65a7c9a803874d0c5422bac37c825621d03f228aa
    libraries:
      libactionlib.so.1d: 2895858bfab2bd8589724badd92f378936cd513b423c9e48e48702dde9b02cfc
      libament_index_cpp.so.0d: 5391f29da58565f4f3f14657c69311ff648c806b7bfb6e6ca4c450c82f900c54
      libapr-1.so.0: 31b524d17bb328af172e5c72fe898c64a050df3a07aa74f8c59c258a1a606e7c
      libaprutil-1.so.0: e93cd47382be119e7719a06732a2cfe4da1623c8d2ed5ca3280e4ddfe593be96
      libb64.so.0d: 9d910643a635b0b534228f1437af9787d8386cf7b955639019ce6f65422b8f37
      libboost_chrono.so.1.74.0: f82c2d0126e5903989c19e41f781cae5185f20dd1efabc3c5aa45cc606443fa4
      libboost_filesystem.so.1.74.0: cc474ce744b3f3028f353de2aa398dc99188a14c0c4a1e8c35a3864c6a1add25
      libboost_program_options.so.1.74.0: 75535a46b7a1e9a6e8034247661728a434ca396fcf0a5da3bd45b9579707d421
      libboost_regex.so.1.74.0: 1e838ab74066205368b1bea8b245eda2dfd90435f328ad9163e7e499a668b56b
      libboost_thread.so.1.74.0: 1775d1c2719ec6cbf60be28c030f79952c2cf707b1be34e3ded524e5083f881e
      libbz2.so.1.0: e4f501c8bd22390e42422691093d8af4e744a3e854809b809948055e8b08bda5
      libc.so.6: 6b4a45352fd0c540a9c7c718f35ce8c8e46a4e482f9d3885a910c32d1a0e1421
      libccd.so.2: 812a6e629b58557c229a73c1c98d31d4fe9ef2324a12d219ad6cf0ef105154b9
      libclass_loader.so.3d: 69d5568089af9d5240d4e1b083f059ac4e2ae054cf68234aecfa4bba5a718cd2
      libconsole_bridge.so.1.0: 5e0f5a3bafca3acb1662fc4787c45183f7c40cad9b910381be43a41c3e88bf81
      libcpp_common.so.0d: c4a5e15e165917204fbfe3608e822bdb1f909daecd27580966f5e7ebebf00f0a
      libcrypt.so.1: 5db18e8a8894ef4746eb8230855b638a5e52e782b2f10deede5f1dad846178bb
      libexpat.so.1: 5284992cab1e026b8fc254576c89e7fcc37bcf43d5b6dc66a9fb1fb1cd400f88
      libgcc_s.so.1: 2bd1552c47799ef67e701e81d4383061fd76059868e446e63560f0dd0d5ec14e
      libicudata.so.72: 5f572a055d6410ab50fc45770d529109dcc4fe8888f3b2834f76730ff19ebf58
      libicui18n.so.72: 6ff8ea51aebfa7b77587a4ac3b691e894263e08a2e9d93b636f0d276e4dcaeb2
      libicuuc.so.72: 6ae74e03d74c29774be16f877aeba4b8c347ea83d8cb43b730fd283e205b375e
      liblodepng.so.0: 89fedb3ce19edfaf5a814c95077dfc6307dd432f1269b8a051592585a97181d6
      liblog4cxx.so.15: 695efc1d5821832030c439bfedb01a7ac45ca2d9e884cfe6840e5349ff0907d8
      liblz4.so.1: 0f0ce52208a22570370eb2e96d250b3c088cb024f15cb7c48565e749eeab7cd5
      libm.so.6: 7f2ca87f652f56b094462474b076749e90e689d0ecb9cb63c7679820b271b4e7
      libmujoco.so.2.2.2: 8e561b7bb70b34f8a61e2d66c1ab2560fe5ad7ea064b5442fc3f024b3659d210
      libpython3.11.so.1.0: 1807c7f3e431db25776966bc90c8762ad5ad473f75f935309584127eb89dabf1
      libqhull_r.so.8.0: 96619e151ec9b30ed48aa39be7fe65ecd289dca35a2cd282472f71ad54fb7918
      librcpputils.so.1d: f4a456e7f36d3cacbe0abd69b282a435672c1d137329746fd6db53f815bffb2f
      librcutils.so.1d: 493b6ab590a58df5fe4bb0a439044caa01cb0dfa124c96ec77b98c66c2ffe6ba
      librosbag_storage.so.4d: 324fe5619bc4a26be34f4fb7b3e0edb85e3186713f48ee82a9ccb01d92318902
      librosconsole.so.3d: 150c0a259e5735274d3fef07a4d66a1f615d5f9307a00e0f95390c714ed69555
      librosconsole_backend_interface.so.3d: 169014dff33f3b04c7b59ea95927fdff040b7ce214cd8fa686c10775506972da
      librosconsole_log4cxx.so.3d: f04182ff6f6116fc8d017807dc6eb25465ffa5e06116b1b74a5209434c2a4cc0
      libroscpp.so.4d: 5a6c7f44404a50d18c2d6d977ef96a08c8e04242291854723b985a8117cd6afd
      libroscpp_serialization.so.0d: 14e8f83e89a99ee6c48091db209026786f68507b39b7ff915ac81d62b7b607cd
      libroslib.so.0d: 47fcae75a9b1857411491df72c85d3d06e0db3fa78658930dce695aab22eb3f5
      libroslz4.so.1d: 58fec30046a1e72a3fce806e0de62d8adcf8bffd604f033fae070f862862971f
      librospack.so.0d: b7ee770be3e90a075c7caf29869a31af5e28e2c852ba42c35cdf07ae92b936b9
      librostime.so.1d: 519fc96dd0ad43ce1d951ca9c4b7396520659dfee929e210deedc290b6acc4ba
      libstdc++.so.6: e7848e32af4932840ba775169041759a2a8dd5a008af360e5c55bce506eebcf4
      libtf2.so.2d: acc8697ca2450eb77abf727cdb7a24d9b1a1124f4b9a51eee8a06962b0c6eb54
      libtf2_ros.so.1d: 6bf6340dcf65f9493dac187e05f20fd6ff16a5ee09895fe13887629803f7789e
      libtinyxml.so.2.6.2: 39a3edcf7e51f56f9bac6c09f00f5bc95448ed30b8b3735c98b546697a1437d5
      libtinyxml2.so.9: 3ecbd64445cefbc318132c1b2f4d44e10b3887a357241b08dcbab695931caa7c
      liburdfdom_model.so.3.0: dce62dca7c5128a12cff84a6394a79c10771585433e34ac80d3ce9aa3816a099
      liburdfdom_world.so.3.0: eaaeb91d01516362dd168e3db7b395f186fca3aef9884debeb854c8de8f85065
      libuuid.so.1: 94176513740e4b8d24a68e6c37a43986b488f2910c9eaa34f69bd7ba8c49307d
      libxmlrpcpp.so.3d: e54605ca49aa11c4e4ab5a07298269d0325f2573db6b35350651fb6bb5e8911d
      libyaml-cpp.so.0.7: 5304502b90c821cf58a1bc19385221093d42b97c9447cd97a6041a72e9756e0c
      libz.so.1: 7e2a72b4c4b38c61e6962de6e3f4a5e9ae692e732c68deead10a7ce2135a7f68
      libcassie_irl_core.so: 79fc823277f00adeeadf9476669d2e733927f7fda71fe08b142a7800e7322b8f
      libcassie_irl_loopback.so: 5922cf2157c198942d2a2462c6a826de94a1e52e400bf58addd2aa5e0e9ff1a5
      libcassie_irl_ros.so: 26b74814057941182cd5862bb4bb8733930e535dfd670e358d773f2291324564
    with_libraries: 482dba3e763335ac6c51adb7899ae1bd9e2b254c1836a8b69f55b9404b78183e
  policy:
    path: /work/pipe_bin/policy
    sha256: c1f924735a38da186261e5eb94151e1e770fe93d4ccfd60673134378df0b097b
    libraries:
      libactionlib.so.1d: 2895858bfab2bd8589724badd92f378936cd513b423c9e48e48702dde9b02cfc
      libament_index_cpp.so.0d: 5391f29da58565f4f3f14657c69311ff648c806b7bfb6e6ca4c450c82f900c54
      libapr-1.so.0: 31b524d17bb328af172e5c72fe898c64a050df3a07aa74f8c59c258a1a606e7c
      libaprutil-1.so.0: e93cd47382be119e7719a06732a2cfe4da1623c8d2ed5ca3280e4ddfe593be96
      libb64.so.0d: 9d910643a635b0b534228f1437af9787d8386cf7b955639019ce6f65422b8f37
      libboost_chrono.so.1.74.0: f82c2d0126e5903989c19e41f781cae5185f20dd1efabc3c5aa45cc606443fa4
      libboost_filesystem.so.1.74.0: cc474ce744b3f3028f353de2aa398dc99188a14c0c4a1e8c35a3864c6a1add25
      libboost_program_options.so.1.74.0: 75535a46b7a1e9a6e8034247661728a434ca396fcf0a5da3bd45b9579707d421
      libboost_regex.so.1.74.0: 1e838ab74066205368b1bea8b245eda2dfd90435f328ad9163e7e499a668b56b
      libboost_thread.so.1.74.0: 1775d1c2719ec6cbf60be28c030f79952c2cf707b1be34e3ded524e5083f881e
      libbz2.so.1.0: e4f501c8bd22390e42422691093d8af4e744a3e854809b809948055e8b08bda5
      libc.so.6: 6b4a45352fd0c540a9c7c718f35ce8c8e46a4e482f9d3885a910c32d1a0e1421
      libccd.so.2: 812a6e629b58557c229a73c1c98d31d4fe9ef2324a12d219ad6cf0ef105154b9
      libclass_loader.so.3d: 69d5568089af9d5240d4e1b083f059ac4e2ae054cf68234aecfa4bba5a718cd2
      libconsole_bridge.so.1.0: 5e0f5a3bafca3acb1662fc4787c45183f7c40cad9b910381be43a41c3e88bf81
      libcpp_common.so.0d: c4a5e15e165917204fbfe3608e822bdb1f909daecd27580966f5e7ebebf00f0a
      libcrypt.so.1: 5db18e8a8894ef4746eb8230855b638a5e52e782b2f10deede5f1dad846178bb
      libexpat.so.1: 5284992cab1e026b8fc254576c89e7fcc37bcf43d5b6dc66a9fb1fb1cd400f88
      libgcc_s.so.1: 2bd1552c47799ef67e701e81d4383061fd76059868e446e63560f0dd0d5ec14e
      libicudata.so.72: 5f572a055d6410ab50fc45770d529109dcc4fe8888f3b2834f76730ff19ebf58
      libicui18n.so.72: 6ff8ea51aebfa7b77587a4ac3b691e894263e08a2e9d93b636f0d276e4dcaeb2
      libicuuc.so.72: 6ae74e03d74c29774be16f877aeba4b8c347ea83d8cb43b730fd283e205b375e
      liblodepng.so.0: 89fedb3ce19edfaf5a814c95077dfc6307dd432f1269b8a051592585a97181d6
      liblog4cxx.so.15: 695efc1d5821832030c439bfedb01a7ac45ca2d9e884cfe6840e5349ff0907d8
      liblz4.so.1: 0f0ce52208a22570370eb2e96d250b3c088cb024f15cb7c48565e749eeab7cd5
      libm.so.6: 7f2ca87f652f56b094462474b076749e90e689d0ecb9cb63c7679820b271b4e7
      libmujoco.so.2.2.2: 8e561b7bb70b34f8a61e2d66c1ab2560fe5ad7ea064b5442fc3f024b3659d210
      libpython3.11.so.1.0: 1807c7f3e431db25776966bc90c8762ad5ad473f75f935309584127eb89dabf1
      libqhull_r.so.8.0: 96619e151ec9b30ed48aa39be7fe65ecd289dca35a2cd282472f71ad54fb7918
      librcpputils.so.1d: f4a456e7f36d3cacbe0abd69b282a435672c1d137329746fd6db53f815bffb2f
      librcutils.so.1d: 493b6ab590a58df5fe4bb0a439044caa01cb0dfa124c96ec77b98c66c2ffe6ba
      librosbag_storage.so.4d: 324fe5619bc4a26be34f4fb7b3e0edb85e3186713f48ee82a9ccb01d92318902
      librosconsole.so.3d: 150c0a259e5735274d3fef07a4d66a1f615d5f9307a00e0f95390c714ed69555
      librosconsole_backend_interface.so.3d: 169014dff33f3b04c7b59ea95927fdff040b7ce214cd8fa686c10775506972da
      librosconsole_log4cxx.so.3d: f04182ff6f6116fc8d017807dc6eb25465ffa5e06116b1b74a5209434c2a4cc0
      libroscpp.so.4d: 5a6c7f44404a50d18c2d6d977ef96a08c8e04242291854723b985a8117cd6afd
      libroscpp_serialization.so.0d: 14e8f83e89a99ee6c48091db209026786f68507b39b7ff915ac81d62b7b607cd
      libroslib.so.0d: 47fcae75a9b1857411491df72c85d3d06e0db3fa78658930dce695aab22eb3f5
      libroslz4.so.1d: 58fec30046a1e72a3fce806e0de62d8adcf8bffd604f033fae070f862862971f
      librospack.so.0d: b7ee770be3e90a075c7caf29869a31af5e28e2c852ba42c35cdf07ae92b936b9
      librostime.so.1d: 519fc96dd0ad43ce1d951ca9c4b7396520659dfee929e210deedc290b6acc4ba
      libstdc++.so.6: e7848e32af4932840ba775169041759a2a8dd5a008af360e5c55bce506eebcf4
      libtf2.so.2d: acc8697ca2450eb77abf727cdb7a24d9b1a1124f4b9a51eee8a06962b0c6eb54
      libtf2_ros.so.1d: 6bf6340dcf65f9493dac187e05f20fd6ff16a5ee09895fe13887629803f7789e
      libtinyxml.so.2.6.2: 39a3edcf7e51f56f9bac6c09f00f5bc95448ed30b8b3735c98b546697a1437d5
      libtinyxml2.so.9: 3ecbd64445cefbc318132c1b2f4d44e10b3887a357241b08dcbab695931caa7c
      liburdfdom_model.so.3.0: dce62dca7c5128a12cff84a6394a79c10771585433e34ac80d3ce9aa3816a099
      liburdfdom_world.so.3.0: eaaeb91d01516362dd168e3db7b395f186fca3aef9884debeb854c8de8f85065
      libuuid.so.1: 94176513740e4b8d24a68e6c37a43986b488f2910c9eaa34f69bd7ba8c49307d
      libxmlrpcpp.so.3d: e54605ca49aa11c4e4ab5a07298269d0325f2573db6b35350651fb6bb5e8911d
      libyaml-cpp.so.0.7: 5304502b90c821cf58a1bc19385221093d42b97c9447cd97a6041a72e9756e0c
      libz.so.1: 7e2a72b4c4b38c61e6962de6e3f4a5e9ae692e732c68deead10a7ce2135a7f68
      libcassie_irl_core.so: 79fc823277f00adeeadf9476669d2e733927f7fda71fe08b142a7800e7322b8f
      libcassie_irl_loopback.so: 5922cf2157c198942d2a2462c6a826de94a1e52e400bf58addd2aa5e0e9ff1a5
      libcassie_irl_ros.so: 26b74814057941182cd5862bb4bb8733930e535dfd670e358d773f2291324564
    with_libraries: ff1798a2603747399bb66abe2b350b85a03b08696ace45c1b9a14780bc89ecee
  read_demonstrations:
    path: /work/pipe_bin/read_demonstrations
    sha256: d5e3443461b59a280a113f109d619537bbd7dfba82dcc5e8f102f1be1c775e22
    libraries:
      libactionlib.so.1d: 2895858bfab2bd8589724badd92f378936cd513b423c9e48e48702dde9b02cfc
      libament_index_cpp.so.0d: 5391f29da58565f4f3f14657c69311ff648c806b7bfb6e6ca4c450c82f900c54
      libapr-1.so.0: 31b524d17bb328af172e5c72fe898c64a050df3a07aa74f8c59c258a1a606e7c
      libaprutil-1.so.0: e93cd47382be119e7719a06732a2cfe4da1623c8d2ed5ca3280e4ddfe593be96
      libb64.so.0d: 9d910643a635b0b534228f1437af9787d8386cf7b955639019ce6f65422b8f37
      libboost_chrono.so.1.74.0: f82c2d0126e5903989c19e41f781cae5185f20dd1efabc3c5aa45cc606443fa4
      libboost_filesystem.so.1.74.0: cc474ce744b3f3028f353de2aa398dc99188a14c0c4a1e8c35a3864c6a1add25
      libboost_program_options.so.1.74.0: 75535a46b7a1e9a6e8034247661728a434ca396fcf0a5da3bd45b9579707d421
      libboost_regex.so.1.74.0: 1e838ab74066205368b1bea8b245eda2dfd90435f328ad9163e7e499a668b56b
      libboost_thread.so.1.74.0: 1775d1c2719ec6cbf60be28c030f79952c2cf707b1be34e3ded524e5083f881e
      libbz2.so.1.0: e4f501c8bd22390e42422691093d8af4e744a3e854809b809948055e8b08bda5
      libc.so.6: 6b4a45352fd0c540a9c7c718f35ce8c8e46a4e482f9d3885a910c32d1a0e1421
      libccd.so.2: 812a6e629b58557c229a73c1c98d31d4fe9ef2324a12d219ad6cf0ef105154b9
      libclass_loader.so.3d: 69d5568089af9d5240d4e1b083f059ac4e2ae054cf68234aecfa4bba5a718cd2
      libconsole_bridge.so.1.0: 5e0f5a3bafca3acb1662fc4787c45183f7c40cad9b910381be43a41c3e88bf81
      libcpp_common.so.0d: c4a5e15e165917204fbfe3608e822bdb1f909daecd27580966f5e7ebebf00f0a
      libcrypt.so.1: 5db18e8a8894ef4746eb8230855b638a5e52e782b2f10deede5f1dad846178bb
      libexpat.so.1: 5284992cab1e026b8fc254576c89e7fcc37bcf43d5b6dc66a9fb1fb1cd400f88
      libgcc_s.so.1: 2bd1552c47799ef67e701e81d4383061fd76059868e446e63560f0dd0d5ec14e
      libicudata.so.72: 5f572a055d6410ab50fc45770d529109dcc4fe8888f3b2834f76730ff19ebf58
      libicui18n.so.72: 6ff8ea51aebfa7b77587a4ac3b691e894263e08a2e9d93b636f0d276e4dcaeb2
      libicuuc.so.72: 6ae74e03d74c29774be16f877aeba4b8c347ea83d8cb43b730fd283e205b375e
      liblodepng.so.0: 89fedb3ce19edfaf5a814c95077dfc6307dd432f1269b8a051592585a97181d6
      liblog4cxx.so.15: 695efc1d5821832030c439bfedb01a7ac45ca2d9e884cfe6840e5349ff0907d8
      liblz4.so.1: 0f0ce52208a22570370eb2e96d250b3c088cb024f15cb7c48565e749eeab7cd5
      libm.so.6: 7f2ca87f652f56b094462474b076749e90e689d0ecb9cb63c7679820b271b4e7
      libmujoco.so.2.2.2: 8e561b7bb70b34f8a61e2d66c1ab2560fe5ad7ea064b5442fc3f024b3659d210
      libpython3.11.so.1.0: 1807c7f3e431db25776966bc90c8762ad5ad473f75f935309584127eb89dabf1
      libqhull_r.so.8.0: 96619e151ec9b30ed48aa39be7fe65ecd289dca35a2cd282472f71ad54fb7918
      librcpputils.so.1d: f4a456e7f36d3cacbe0abd69b282a435672c1d137329746fd6db53f815bffb2f
      librcutils.so.1d: 493b6ab590a58df5fe4bb0a439044caa01cb0dfa124c96ec77b98c66c2ffe6ba
      librosbag_storage.so.4d: 324fe5619bc4a26be34f4fb7b3e0edb85e3186713f48ee82a9ccb01d92318902
      librosconsole.so.3d: 150c0a259e5735274d3fef07a4d66a1f615d5f9307a00e0f95390c714ed69555
      librosconsole_backend_interface.so.3d: 169014dff33f3b04c7b59ea95927fdff040b7ce214cd8fa686c10775506972da
      librosconsole_log4cxx.so.3d: f04182ff6f6116fc8d017807dc6eb25465ffa5e06116b1b74a5209434c2a4cc0
      libroscpp.so.4d: 5a6c7f44404a50d18c2d6d977ef96a08c8e04242291854723b985a8117cd6afd
      libroscpp_serialization.so.0d: 14e8f83e89a99ee6c48091db209026786f68507b39b7ff915ac81d62b7b607cd
      libroslib.so.0d: 47fcae75a9b1857411491df72c85d3d06e0db3fa78658930dce695aab22eb3f5
      libroslz4.so.1d: 58fec30046a1e72a3fce806e0de62d8adcf8bffd604f033fae070f862862971f
      librospack.so.0d: b7ee770be3e90a075c7caf29869a31af5e28e2c852ba42c35cdf07ae92b936b9
      librostime.so.1d: 519fc96dd0ad43ce1d951ca9c4b7396520659dfee929e210deedc290b6acc4ba
      libstdc++.so.6: e7848e32af4932840ba775169041759a2a8dd5a008af360e5c55bce506eebcf4
      libtf2.so.2d: acc8697ca2450eb77abf727cdb7a24d9b1a1124f4b9a51eee8a06962b0c6eb54
      libtf2_ros.so.1d: 6bf6340dcf65f9493dac187e05f20fd6ff16a5ee09895fe13887629803f7789e
      libtinyxml.so.2.6.2: 39a3edcf7e51f56f9bac6c09f00f5bc95448ed30b8b3735c98b546697a1437d5
      libtinyxml2.so.9: 3ecbd64445cefbc318132c1b2f4d44e10b3887a357241b08dcbab695931caa7c
      liburdfdom_model.so.3.0: dce62dca7c5128a12cff84a6394a79c10771585433e34ac80d3ce9aa3816a099
      liburdfdom_world.so.3.0: eaaeb91d01516362dd168e3db7b395f186fca3aef9884debeb854c8de8f85065
      libuuid.so.1: 94176513740e4b8d24a68e6c37a43986b488f2910c9eaa34f69bd7ba8c49307d
      libxmlrpcpp.so.3d: e54605ca49aa11c4e4ab5a07298269d0325f2573db6b35350651fb6bb5e8911d
      libyaml-cpp.so.0.7: 5304502b90c821cf58a1bc19385221093d42b97c9447cd97a6041a72e9756e0c
      libz.so.1: 7e2a72b4c4b38c61e6962de6e3f4a5e9ae692e732c68deead10a7ce2135a7f68
      libcassie_irl_core.so: 79fc823277f00adeeadf9476669d2e733927f7fda71fe08b142a7800e7322b8f
      libcassie_irl_loopback.so: 5922cf2157c198942d2a2462c6a826de94a1e52e400bf58addd2aa5e0e9ff1a5
      libcassie_irl_ros.so: 26b74814057941182cd5862bb4bb8733930e535dfd670e358d773f2291324564
    with_libraries: 1d3ed3611e6b854c6a3bc48eef28044615d1d2a3d161d0c5260968a959590e13
files:
  results/pipeline/small/demos/expert.launch: c0f90dcc6cc8c709a048d318f686e4b1d32115dab81f50b2a990198f46474714
commands:
- /work/pipe_bin/read_demonstrations /work/main/results/pipeline/small/demos/expert.bag --trajectory /work/main/results/pipeline/small/gait/walk.traj
  --action-scale 0.25 --out /work/main/results/pipeline/small/demos/expert_transitions.bin
outputs:
  bag: results/pipeline/small/demos/expert.bag
  transitions: results/pipeline/small/demos/expert_transitions.bin
samples_total: 0
jobs_done:
- record_expert
- read_demonstrations
wall_seconds: 27.931
finished: '2026-12-15T15:51:07+00:00'
output_sha256:
  bag: 37e445df9398dcb0d864fea9ca27f4a863dabdc667dab4f97cff9b422911cc17
  transitions: 935329f5242d27369040ead1b2f52919a0e91ad43949b5e35a026d3c038225ec
manifest:
  expert_seed: 0
  policy: results/pipeline/small/expert/s0/policy_mlp.yaml
  bag: results/pipeline/small/demos/expert.bag
  transitions: results/pipeline/small/demos/expert_transitions.bin
  episodes: 10
  episode_steps: 400
  transitions_count: 3991
  episodes_read: 10
  falls: 0
