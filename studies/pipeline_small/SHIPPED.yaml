# scripts/ship_pipeline.py: what of the pipeline run was copied here and what was left out
from: results/pipeline/small
copied: '2026-12-15T17:12:29+00:00'
command: scripts/ship_pipeline.py results/pipeline/small studies/pipeline_small
unfinished_stages: []
max_bytes_per_file: 1500000
kept:
  adaptation/STAGE.yaml:
    bytes: 31997
    sha256: 1a4475c67260886906e5d4fdbd3e4a546f1856a257b8d5a31bc0207d75161013
  adaptation/base.yaml:
    bytes: 472
    sha256: 0cc8853b0b937d216f7bfe0b16d0f7be5f96007b40deb567df6834dea89fab54
  adaptation/log.txt:
    bytes: 2951
    sha256: b2f8be00283b0053c7358cca2782feadfccbb739b7fb8530f5989db0f2689d87
  adaptation/sac_adaptation.yaml:
    bytes: 681
    sha256: c60a866cc3c2fb7b72533fea0a5d4560361637bae376f809061e0b391201e191
  adaptation/study.yaml:
    bytes: 683
    sha256: b973a09270656f062a4f54f192044404caee0532fe7b181db560a42218d787a5
  adaptation/artefacts/gravel-hand-s1/env.yaml:
    bytes: 353
    sha256: bc6985c5d5e49b4f16d66762f14b57824926790d13fd7c0d34b3c997d07a96da
  adaptation/artefacts/gravel-hand-s1/eval_sine.yaml:
    bytes: 5720
    sha256: ca51f250c1f0e2e6516514cc7e5776e2b1197b461ae729bfe37b3450d1f56312
  adaptation/artefacts/gravel-hand-s1/evaluation.yaml:
    bytes: 5704
    sha256: 0813c36a3e391e607f27ea86e490f3edb2fde2238c763e0c5d09a60be0486c2e
  adaptation/artefacts/gravel-hand-s1/metrics.csv:
    bytes: 3654
    sha256: cf03e63cad306a2548d4e29c956b774682da2e9fb9dd22b6f81c3fc9bfb69bac
  adaptation/artefacts/gravel-hand-s1/policy_mlp.yaml:
    bytes: 1224671
    sha256: 82c51a647e4543c38a74a15c6f669bcd1206a08e2723fe720fbe36207924ef8b
  adaptation/artefacts/gravel-hand-s1/provenance.yaml:
    bytes: 709
    sha256: b4072ec4ade2515794ab5e014b82da153765f67870f6e8f485ec7943ab5f4e95
  adaptation/artefacts/gravel-hand-s1/run.yaml:
    bytes: 588
    sha256: cc77f7cc9aef611e7f959913d801c3fe91954d7545ff816ce98422caadafab03
  adaptation/artefacts/gravel-hand-s1/trace.csv:
    bytes: 10148
    sha256: af98a066c91869e1dbd247c1e1ebd6fa07cefe4ed477b876076c8411b004a86c
  adaptation/artefacts/gravel-hand-s1/trace_sine.csv:
    bytes: 7815
    sha256: 39a4ee769ec7f0bfe484efe95f94207ff1686e28dfd3e29d608054efeee87c8b
  adaptation/artefacts/gravel-hand_learned-s1/env.yaml:
    bytes: 446
    sha256: 4030dd62647b3fd3197f9a01fb5605b6f606e62e10208074bd2c5777652d7e50
  adaptation/artefacts/gravel-hand_learned-s1/eval_sine.yaml:
    bytes: 5941
    sha256: 61b22138094204bd29f75bc6f8b3ab5058b55717b11d5ae89c1171114c4a0c94
  adaptation/artefacts/gravel-hand_learned-s1/evaluation.yaml:
    bytes: 5930
    sha256: 9184786a0cdf2d5e7b9beeda231a813e8ebf8ba1855e52f8316eb317ff18dbda
  adaptation/artefacts/gravel-hand_learned-s1/metrics.csv:
    bytes: 3657
    sha256: 61b6cc3d453ba205684d2d87b32d51f34549abb4901d6d20fa2f4bd6bfbd6464
  adaptation/artefacts/gravel-hand_learned-s1/policy_mlp.yaml:
    bytes: 1228552
    sha256: 37663d9df3de61f1221edcf1c2222d5c9474e1ab02937b653cf81ac298c924e7
  adaptation/artefacts/gravel-hand_learned-s1/provenance.yaml:
    bytes: 772
    sha256: f3a8f0b883c9c5653d8043baac4b04aac8805a9fffb0c65cc2a63688731745e0
  adaptation/artefacts/gravel-hand_learned-s1/run.yaml:
    bytes: 707
    sha256: 760f52c5cba05afcee46469c0c991afc450a7a013c7fe15feddae6ba1581f2ce
  adaptation/artefacts/gravel-hand_learned-s1/trace.csv:
    bytes: 10504
    sha256: 45d1ff76b31d314a684493dad8477720b8d612d3b65dd7b9f5ffb4dd1d29f48b
  adaptation/artefacts/gravel-hand_learned-s1/trace_sine.csv:
    bytes: 8234
    sha256: fde6c55ad68c21c9ce2c3d9aa55495eb14c06685395b721b5ae427abe36b1f8b
  analysis/STAGE.yaml:
    bytes: 34111
    sha256: 926b9fa06909e32707e29a2f1dddfa41a45b1231b6781e042159d4aad77a82cf
  analysis/log.txt:
    bytes: 13529
    sha256: cf5b697f9b4401e63d48c0963a3c00b0ba87cbd9212b4071a95aa941679b5d0e
  analysis/rank_correlation.yaml:
    bytes: 1392
    sha256: f7f5c6ac3a661fbeb9f2f0146302a80e6a751c7b61cfaef51cab871e77c817d5
  analysis/s0/gait_events.csv:
    bytes: 5154
    sha256: e2a9a7bd487e2ab7415530b7377adcda0a3b20247848807c2bdf51c5de3b8eb0
  analysis/s0/ranking.csv:
    bytes: 3386
    sha256: dea0056f969fd7779f202e1ebee8fbfea2ee54975d9d37efc6b7700ee8c283c2
  analysis/s0/summary.yaml:
    bytes: 3630
    sha256: 5ea172b8907080669e94095b00d6499f3a661a0382d1e4549ceb63635c28968f
  analysis/s1/gait_events.csv:
    bytes: 5559
    sha256: 32460a54f56df06d4e5b01c4f63d100a2db7a8f19397a1a78879b82ac0ead870
  analysis/s1/ranking.csv:
    bytes: 3375
    sha256: 337f20fd76461d4e1b6b2ff734894113d7edfc087745298bd6251259f5cf56c7
  analysis/s1/summary.yaml:
    bytes: 3633
    sha256: f2db5bfb393ed96e349a851db15b65ab636921a060bc561cb34d9a3951c8bb70
  analysis/s2/gait_events.csv:
    bytes: 5587
    sha256: 178ff8ed3c5296d10bbed82fcd6fc1da44c1cefb27a6f13dfafbf459a748ea54
  analysis/s2/ranking.csv:
    bytes: 3368
    sha256: 7cb4055bf463790a44ca21e12a4d071bc31c1bdb018685cceead531419c52a35
  analysis/s2/summary.yaml:
    bytes: 3597
    sha256: c46c618f61e501c79307ceb3128740e2bfad65d948a6abb5a585c69e3b18bdbb
  demos/STAGE.yaml:
    bytes: 18518
    sha256: 491a8805615e72bec25ec72290e4cc25dc94c52900104f3f588e8b5929d75672
  demos/log.txt:
    bytes: 7521
    sha256: b59fe7b23b2a1d50b20781bd6624491fcc9c27b86ba2c5ea9628c685a28fe03d
  expert/STAGE.yaml:
    bytes: 30730
    sha256: 9a6cb9f1511a065acbefca5ec8bcf8e169a391f32b19371e69ce12d9b7fb98e2
  expert/log.txt:
    bytes: 27527
    sha256: d9d5747700c1e223af7e18b1a1ba204344a62db11f7e4032cd814b06f3664bf3
  expert/configs/train.yaml:
    bytes: 661
    sha256: 028df7ff3a28830ae342ed825317b054acde1ca43d5d0216253d9ba155caf2ec
  expert/s0/metrics.csv:
    bytes: 5954
    sha256: 4fd8a954962495be285fd570c2b5ea5fad363bd6c48a509fc1f60de48a043f59
  expert/s0/policy_mlp.yaml:
    bytes: 1212322
    sha256: ffda028d5fa8fc42ddb4920def6e013adffcdadb4e1b03dcf9072ee8ce6bea82
  expert/s0/provenance.yaml:
    bytes: 637
    sha256: 0eadd6eb3ee383622fafbfbcedd0e6ee29b5d087f6b69fe90bf564a0699a7b56
  expert/s1/metrics.csv:
    bytes: 5936
    sha256: 0ed82d132f32872796dcbd49da60eb0ad1705806b46c357bb4e6cea1eede8fc0
  expert/s1/policy_mlp.yaml:
    bytes: 1212519
    sha256: 1a63c275db4e4e2c4f791a774151bdc28f85a7ab6be48b0f99c2e6cda299e544
  expert/s1/provenance.yaml:
    bytes: 623
    sha256: d28a80c7c04d63d40964bec02d90dd7b72c4ec79e2020023b1ec783a202dfc53
  expert/s2/metrics.csv:
    bytes: 5954
    sha256: 1be8f5be9b0cf66f42d7b9889cd15b4a434ced4684960580358f5f2c29ac7a4c
  expert/s2/policy_mlp.yaml:
    bytes: 1211723
    sha256: 8c99f80827e119d5226c41f7460e71f585405a6a5e1904a999421c6d6352701f
  expert/s2/provenance.yaml:
    bytes: 629
    sha256: 09975b2a7165c0f333635439b3cc80c1853d096a006e55a3a64624417709ebd4
  expert_eval/STAGE.yaml:
    bytes: 4999
    sha256: 9c467535b86dc798d4c6438b4848b6b2e963c6a9cefea0e54ec2c41c303f617d
  expert_eval/log.txt:
    bytes: 5250
    sha256: 3641fc21d0509d2c4e64f2b10520e6d4740468dec475f4b98641f0d80228505c
  expert_eval/s0.yaml:
    bytes: 413
    sha256: df23aa4793a8d1539ac071b76c284ab5c00c5f368fde775bbf5e8a7c68b05c9e
  expert_eval/s1.yaml:
    bytes: 413
    sha256: 54714b696d7892d3cab83a74c55c8a8332529c38a01ddb7a708b80fc6be97316
  expert_eval/s2.yaml:
    bytes: 414
    sha256: 813c622768efccf418dac9f58767f13206b9bfbe01fb41f85bfa3a8fa723c04b
  gait/STAGE.yaml:
    bytes: 3145
    sha256: 7ea08918be0781ff4a1d0314067e90a3cea0910e287307b32bface1a5e086add
  gait/imitation.yaml:
    bytes: 465
    sha256: b59035cfe0a666ff09ca9e6844b47f535e74424d9b56478404e66ee7314009d5
  gait/log.txt:
    bytes: 823
    sha256: 665337d0bd1e8fbb643e819b34a76f88698aa5340312c75aa4ee6ae1bbc6443c
  gait/walk.traj:
    bytes: 38613
    sha256: a71e86fef7f47afd2b942cad52e9c2b114936948afb2445f4e189db3ce45a10f
  ipmd/STAGE.yaml:
    bytes: 31615
    sha256: bbf69165cb1e81e2a80df63289d3bc00cc79a28bbff81034edfa1193ab18f6b6
  ipmd/log.txt:
    bytes: 29478
    sha256: 7235fa1459a1629b3b4329447039df024929549b29b10d6c5f1ae618f6e847a0
  ipmd/configs/s0.yaml:
    bytes: 901
    sha256: a5862780c47879758096e7534c20ed3bf5aa6434bb4bff753ee660fb77807b0a
  ipmd/configs/s1.yaml:
    bytes: 901
    sha256: 0a95e9c5f98d77c8411c8ab8459f12d417a224d75e652080a2785cc9c694244f
  ipmd/configs/s2.yaml:
    bytes: 901
    sha256: ebe7ae76394a764297e6e33f013d47fdef61b45ab1b089ca1f1efc128b4a6d8d
  ipmd/s0/metrics.csv:
    bytes: 4665
    sha256: 6a88d7e85681f25b0f096b4b98a10c45af3af1f5167ce6b5d1fa3ea285c2c062
  ipmd/s0/policy_mlp.yaml:
    bytes: 1222216
    sha256: 44a9f0036ae307e1e559af904af5597a555d2a36697351d7f1e1ca811ac42f8f
  ipmd/s0/provenance.yaml:
    bytes: 691
    sha256: 4ff98e3311b1848e3eef1a47b2a21f9bf7abd1b777e5bfd3c6bb8493ca99a438
  ipmd/s0/reward_mlp.yaml:
    bytes: 1235229
    sha256: f33e4a064b992299141b6e6a67bd58aa0aabd683278c3c8298f220f81c221e16
  ipmd/s1/metrics.csv:
    bytes: 4636
    sha256: 4bd5ec3c2c7d0b7fcbed51bff0e692deff0c4b657c7191f70fe1cd4b8c0e3cef
  ipmd/s1/policy_mlp.yaml:
    bytes: 1220752
    sha256: eb56a33fe2f427a72e771621370058b6b6595ec42bdc057a3f6f2b8e9be618cc
  ipmd/s1/provenance.yaml:
    bytes: 691
    sha256: 0f6b6a8e5e7c435fb318dd8cc510a2966c6b564bd4e5a8b4fa184112e0aefc2e
  ipmd/s1/reward_mlp.yaml:
    bytes: 1235029
    sha256: 164915e4bc1aa7ed015260d272a4c2de92f440d2aca4073f034fe5f8466dda4d
  ipmd/s2/metrics.csv:
    bytes: 4662
    sha256: ef57759f04fa56bf8beee222ff8b38ac0109a4a48dc812021522bff9edf07854
  ipmd/s2/policy_mlp.yaml:
    bytes: 1221477
    sha256: 3856eca28948bebd91ad2d9549ac21fc95327b9f35845244b86837c2d3525fee
  ipmd/s2/provenance.yaml:
    bytes: 687
    sha256: 40134f46348213367979789cbf2c4676126ad620a0bc251a74f8c72edfc183a5
  ipmd/s2/reward_mlp.yaml:
    bytes: 1234149
    sha256: 638dfbe3b179d76063952bf1d0df2d7e6cb26f92135c8df07345626bcdc64732
  irl_bags/STAGE.yaml:
    bytes: 13395
    sha256: c9e608be5104b5ae6f601e3448970a029f244c0597b68188d236409e8d4da303
  irl_bags/log.txt:
    bytes: 19821
    sha256: 0c615247adb88c386999142959a45ea66503d1543997c061d9667283c07271d7
  irl_eval/STAGE.yaml:
    bytes: 5799
    sha256: c12e2b2b06d70028881bdd41b7802ae9688264161fa2b407b12b2e18f261cef0
  irl_eval/expert.yaml:
    bytes: 413
    sha256: df23aa4793a8d1539ac071b76c284ab5c00c5f368fde775bbf5e8a7c68b05c9e
  irl_eval/log.txt:
    bytes: 7265
    sha256: 97355426fe34b80cdc65da60aa3cd616f3b0ab9fbb7891074883c645123c638f
  irl_eval/ratio.yaml:
    bytes: 347
    sha256: 9614c57414e437cabc9db929e456af399736ce012856d29330e8b0539bc84ad1
  irl_eval/s0.yaml:
    bytes: 427
    sha256: b542541f7f5ea1b85ba2062f8561d75ff1c90642a9ebd3bb2180191d470bd635
  irl_eval/s1.yaml:
    bytes: 413
    sha256: a1104666078d1428ac2eda96c0cb085268bb3616da3117b6cd30cd252936b1e5
  irl_eval/s2.yaml:
    bytes: 428
    sha256: 999788b3d480b264d29e6fd5cf7fd13111c6533dc42c424b860c60a3ae474bc3
left_out_bytes:
  report/: 2418405
  ipmd.superseded-20261215T155530/: 607892233
  .lock: 0
  adaptation/work/: 2418963522
  analysis/s0/attributions.csv: 1689527
  analysis/s0/vdn.pt: 409409
  analysis/s1/attributions.csv: 1671667
  analysis/s1/vdn.pt: 409409
  analysis/s2/attributions.csv: 1674095
  analysis/s2/vdn.pt: 409409
  demos/ros_home/: 51634
  demos/expert.bag: 5492434
  demos/expert.launch: 672
  demos/expert_transitions.bin: 2394640
  expert/s0/checkpoints/: 1207845814
  expert/s0/policy.pt: 363218
  expert/s1/checkpoints/: 1207846066
  expert/s1/policy.pt: 363218
  expert/s2/checkpoints/: 1207845872
  expert/s2/policy.pt: 363218
  ipmd/s0/checkpoints/: 1209962468
  ipmd/s0/policy.pt: 363218
  ipmd/s1/checkpoints/: 1209962392
  ipmd/s1/policy.pt: 363218
  ipmd/s2/checkpoints/: 1209962484
  ipmd/s2/policy.pt: 363218
  irl_bags/ros_home/: 146549
  irl_bags/s0.bag: 1659632
  irl_bags/s0.launch: 668
  irl_bags/s1.bag: 1659770
  irl_bags/s1.launch: 668
  irl_bags/s2.bag: 1659793
  irl_bags/s2.launch: 668
left_out_total_bytes: 10304209208
