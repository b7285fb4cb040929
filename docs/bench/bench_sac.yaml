bench_record_v1:
  bench: "bench_sac"
  command: "catkin_ws/devel/lib/cassie_irl/bench_sac --updates 400 --rounds 8 --out docs/bench/bench_sac.yaml"
  commit: "20eae53+dirty (its one uncommitted source change, src/rl/ipmd.cpp, is 5a001a5)"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-24T08:53:16Z"
  load_before: 0.98
  load_after: 1.32
  figures:
    sgemm_512x256x256_gflops: 132.522
    sac_update_fused_ms: 11.9285
    ipmd_update_fused_every1_ms: 16.8743
    ipmd_update_fused_every10_ms: 13.068
    sac_update_autograd_ms: 14.7439
    ipmd_update_autograd_every1_ms: 20.4923
    ipmd_update_autograd_every10_ms: 15.263
    torch_policy_inference_batch1_us: 28.1459
    sequential_e2e_samples_per_s: 293.027
    e2e_fused_bound_samples_per_s: 337.599
    e2e_fused_measured_samples_per_s: 323.741
    e2e_fused_percent_of_bound: 95.8952
    e2e_autograd_bound_samples_per_s: 286.626
    e2e_autograd_measured_samples_per_s: 278.491
    e2e_autograd_percent_of_bound: 97.1618
    sac_b256_t1_sgemm_gflops: 133.737
    sac_b256_t1_bound_ms: 5.96276
    sac_b256_t1_fused_ms: 6.11587
    sac_b256_t1_autograd_ms: 7.69803
    sac_b256_t1_pytorch_ms: 8.16095
    sac_b256_t1_fused_over_pytorch: 0.749407
    sac_b256_t1_fused_percent_of_sgemm_bound: 97.4965
    sac_b256_t2_sgemm_gflops: 209.175
    sac_b256_t2_bound_ms: 3.81232
    sac_b256_t2_fused_ms: 5.14469
    sac_b256_t2_autograd_ms: 6.34703
    sac_b256_t2_pytorch_ms: 6.83715
    sac_b256_t2_fused_over_pytorch: 0.752461
    sac_b256_t2_fused_percent_of_sgemm_bound: 74.102
    sac_b512_t1_sgemm_gflops: 135.021
    sac_b512_t1_bound_ms: 11.8121
    sac_b512_t1_fused_ms: 11.9376
    sac_b512_t1_autograd_ms: 14.5796
    sac_b512_t1_pytorch_ms: 14.8826
    sac_b512_t1_fused_over_pytorch: 0.802114
    sac_b512_t1_fused_percent_of_sgemm_bound: 98.9487
    sac_b512_t2_sgemm_gflops: 222.542
    sac_b512_t2_bound_ms: 7.16667
    sac_b512_t2_fused_ms: 9.2763
    sac_b512_t2_autograd_ms: 11.0696
    sac_b512_t2_pytorch_ms: 11.5078
    sac_b512_t2_fused_over_pytorch: 0.806088
    sac_b512_t2_fused_percent_of_sgemm_bound: 77.2578
    ipmd_every1_t1_fused_ms: 18.6727
    ipmd_every1_t1_autograd_ms: 22.2931
    ipmd_every1_t1_pytorch_ms: 22.5954
    ipmd_every1_t1_fused_over_pytorch: 0.826393
    ipmd_every1_t2_fused_ms: 11.6155
    ipmd_every1_t2_autograd_ms: 14.0665
    ipmd_every1_t2_pytorch_ms: 14.1436
    ipmd_every1_t2_fused_over_pytorch: 0.821255
    ipmd_every10_t1_fused_ms: 14.1629
    ipmd_every10_t1_autograd_ms: 17.1671
    ipmd_every10_t1_pytorch_ms: 17.7157
    ipmd_every10_t1_fused_over_pytorch: 0.799451
    ipmd_every10_t2_fused_ms: 10.2865
    ipmd_every10_t2_autograd_ms: 12.1861
    ipmd_every10_t2_pytorch_ms: 12.3168
    ipmd_every10_t2_fused_over_pytorch: 0.835162
  units:
    sgemm_512x256x256_gflops: "GFLOP/s"
    sac_update_fused_ms: "ms (batch 512, mean)"
    ipmd_update_fused_every1_ms: "ms (batch 512, mean)"
    ipmd_update_fused_every10_ms: "ms (batch 512, mean)"
    sac_update_autograd_ms: "ms (batch 512, mean)"
    ipmd_update_autograd_every1_ms: "ms (batch 512, mean)"
    ipmd_update_autograd_every10_ms: "ms (batch 512, mean)"
    torch_policy_inference_batch1_us: "us (LibTorch actor)"
    sequential_e2e_samples_per_s: "samples/s (4 envs / 2 threads, one thread learning)"
    e2e_fused_bound_samples_per_s: "samples/s"
    e2e_fused_measured_samples_per_s: "samples/s"
    e2e_fused_percent_of_bound: "% (aim >= 90)"
    e2e_autograd_bound_samples_per_s: "samples/s"
    e2e_autograd_measured_samples_per_s: "samples/s"
    e2e_autograd_percent_of_bound: "% (aim >= 90)"
    sac_b256_t1_sgemm_gflops: "GFLOP/s"
    sac_b256_t1_bound_ms: "ms"
    sac_b256_t1_fused_ms: "ms (median)"
    sac_b256_t1_autograd_ms: "ms (median)"
    sac_b256_t1_pytorch_ms: "ms (median)"
    sac_b256_t1_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b256_t1_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b256_t2_sgemm_gflops: "GFLOP/s"
    sac_b256_t2_bound_ms: "ms"
    sac_b256_t2_fused_ms: "ms (median)"
    sac_b256_t2_autograd_ms: "ms (median)"
    sac_b256_t2_pytorch_ms: "ms (median)"
    sac_b256_t2_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b256_t2_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b512_t1_sgemm_gflops: "GFLOP/s"
    sac_b512_t1_bound_ms: "ms"
    sac_b512_t1_fused_ms: "ms (median)"
    sac_b512_t1_autograd_ms: "ms (median)"
    sac_b512_t1_pytorch_ms: "ms (median)"
    sac_b512_t1_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b512_t1_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b512_t2_sgemm_gflops: "GFLOP/s"
    sac_b512_t2_bound_ms: "ms"
    sac_b512_t2_fused_ms: "ms (median)"
    sac_b512_t2_autograd_ms: "ms (median)"
    sac_b512_t2_pytorch_ms: "ms (median)"
    sac_b512_t2_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b512_t2_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    ipmd_every1_t1_fused_ms: "ms (median, batch 512)"
    ipmd_every1_t1_autograd_ms: "ms (median, batch 512)"
    ipmd_every1_t1_pytorch_ms: "ms (median, batch 512)"
    ipmd_every1_t1_fused_over_pytorch: "x (aim <= 0.75)"
    ipmd_every1_t2_fused_ms: "ms (median, batch 512)"
    ipmd_every1_t2_autograd_ms: "ms (median, batch 512)"
    ipmd_every1_t2_pytorch_ms: "ms (median, batch 512)"
    ipmd_every1_t2_fused_over_pytorch: "x (aim <= 0.75)"
    ipmd_every10_t1_fused_ms: "ms (median, batch 512)"
    ipmd_every10_t1_autograd_ms: "ms (median, batch 512)"
    ipmd_every10_t1_pytorch_ms: "ms (median, batch 512)"
    ipmd_every10_t1_fused_over_pytorch: "x (aim <= 0.75)"
    ipmd_every10_t2_fused_ms: "ms (median, batch 512)"
    ipmd_every10_t2_autograd_ms: "ms (median, batch 512)"
    ipmd_every10_t2_pytorch_ms: "ms (median, batch 512)"
    ipmd_every10_t2_fused_over_pytorch: "x (aim <= 0.75)"
  notes:
    reference: "/usr/bin/python3, torch 1.13.0a0"
    blas: "OpenBLAS, Haswell (AVX2) kernels (OPENBLAS_CORETYPE=Haswell, set by this VM's environment; added by hand: bench_sac prints it since the next commit)"
