bench_record_v1:
  bench: "bench_sac"
  command: "OPENBLAS_CORETYPE=SKYLAKEX catkin_ws/devel/lib/cassie_irl/bench_sac --updates 400 --rounds 8 --out docs/bench/bench_sac_avx512.yaml"
  commit: "f75e63b"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-24T09:22:57Z"
  load_before: 2.82
  load_after: 1.24
  figures:
    sgemm_512x256x256_gflops: 259.484
    sac_update_fused_ms: 6.71043
    ipmd_update_fused_every1_ms: 9.76773
    ipmd_update_fused_every10_ms: 7.48981
    sac_update_autograd_ms: 8.28317
    ipmd_update_autograd_every1_ms: 11.4518
    ipmd_update_autograd_every10_ms: 9.1997
    torch_policy_inference_batch1_us: 12.1581
    sequential_e2e_samples_per_s: 400.061
    e2e_fused_bound_samples_per_s: 580.629
    e2e_fused_measured_samples_per_s: 606.084
    e2e_fused_percent_of_bound: 104.384
    e2e_autograd_bound_samples_per_s: 481.646
    e2e_autograd_measured_samples_per_s: 441.883
    e2e_autograd_percent_of_bound: 91.7443
    sac_b256_t1_sgemm_gflops: 248.633
    sac_b256_t1_bound_ms: 3.2073
    sac_b256_t1_fused_ms: 3.62781
    sac_b256_t1_autograd_ms: 4.70504
    sac_b256_t1_pytorch_ms: 5.06035
    sac_b256_t1_fused_over_pytorch: 0.716908
    sac_b256_t1_fused_percent_of_sgemm_bound: 88.4088
    sac_b256_t2_sgemm_gflops: 367.82
    sac_b256_t2_bound_ms: 2.16802
    sac_b256_t2_fused_ms: 2.54498
    sac_b256_t2_autograd_ms: 3.2981
    sac_b256_t2_pytorch_ms: 3.73115
    sac_b256_t2_fused_over_pytorch: 0.68209
    sac_b256_t2_fused_percent_of_sgemm_bound: 85.1882
    sac_b512_t1_sgemm_gflops: 251.501
    sac_b512_t1_bound_ms: 6.34146
    sac_b512_t1_fused_ms: 6.9543
    sac_b512_t1_autograd_ms: 8.51278
    sac_b512_t1_pytorch_ms: 8.8822
    sac_b512_t1_fused_over_pytorch: 0.782948
    sac_b512_t1_fused_percent_of_sgemm_bound: 91.1876
    sac_b512_t2_sgemm_gflops: 431.208
    sac_b512_t2_bound_ms: 3.69864
    sac_b512_t2_fused_ms: 4.6427
    sac_b512_t2_autograd_ms: 5.4845
    sac_b512_t2_pytorch_ms: 5.94945
    sac_b512_t2_fused_over_pytorch: 0.780357
    sac_b512_t2_fused_percent_of_sgemm_bound: 79.6657
    ipmd_every1_t1_fused_ms: 9.99064
    ipmd_every1_t1_autograd_ms: 12.1695
    ipmd_every1_t1_pytorch_ms: 12.223
    ipmd_every1_t1_fused_over_pytorch: 0.817364
    ipmd_every1_t2_fused_ms: 8.71513
    ipmd_every1_t2_autograd_ms: 10.7889
    ipmd_every1_t2_pytorch_ms: 8.3275
    ipmd_every1_t2_fused_over_pytorch: 1.04655
    ipmd_every10_t1_fused_ms: 7.64187
    ipmd_every10_t1_autograd_ms: 9.34731
    ipmd_every10_t1_pytorch_ms: 9.7869
    ipmd_every10_t1_fused_over_pytorch: 0.780827
    ipmd_every10_t2_fused_ms: 7.56759
    ipmd_every10_t2_autograd_ms: 8.87432
    ipmd_every10_t2_pytorch_ms: 9.08635
    ipmd_every10_t2_fused_over_pytorch: 0.832852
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
    blas: "OpenBLAS, SkylakeX (AVX-512) kernels (OPENBLAS_CORETYPE=SKYLAKEX, for this process and the reference it starts; added by hand: bench_sac prints it since the next commit)"
