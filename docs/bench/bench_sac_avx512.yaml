bench_record_v1:
  bench: "bench_sac"
  command: "./catkin_ws/devel/lib/cassie_irl/bench_sac --updates 400 --rounds 8 --out docs/bench/bench_sac_avx512.yaml"
  commit: "18948e2+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-24T14:04:55Z"
  load_before: 1.35
  load_after: 1.22
  figures:
    sgemm_512x256x256_gflops: 222.02
    sac_update_fused_ms: 7.60786
    ipmd_update_fused_every1_ms: 10.2813
    ipmd_update_fused_every10_ms: 8.062
    sac_update_autograd_ms: 10.3144
    ipmd_update_autograd_every1_ms: 14.1659
    ipmd_update_autograd_every10_ms: 11.1751
    torch_policy_inference_batch1_us: 14.3178
    sequential_e2e_samples_per_s: 364.759
    e2e_fused_bound_samples_per_s: 499.977
    e2e_fused_measured_samples_per_s: 498.588
    e2e_fused_percent_of_bound: 99.7221
    e2e_autograd_bound_samples_per_s: 349.833
    e2e_autograd_measured_samples_per_s: 349.338
    e2e_autograd_percent_of_bound: 99.8586
    e2e_fused_batch256_bound_samples_per_s: 611.262
    e2e_fused_batch256_measured_samples_per_s: 633.68
    e2e_fused_batch256_percent_of_bound: 103.667
    sac_b256_t1_sgemm_gflops: 201.731
    sac_b256_t1_bound_ms: 3.8055
    sac_b256_t1_fused_ms: 4.47694
    sac_b256_t1_autograd_ms: 6.24378
    sac_b256_t1_pytorch_ms: 6.72815
    sac_b256_t1_fused_over_pytorch: 0.665404
    sac_b256_t1_fused_percent_of_sgemm_bound: 85.0024
    sac_b256_t1_side_by_side_bound_ms: 3.8055
    sac_b256_t1_fused_percent_of_side_by_side_bound: 85.0024
    sac_b256_t2_sgemm_gflops: 299.3
    sac_b256_t2_bound_ms: 2.56495
    sac_b256_t2_fused_ms: 2.63776
    sac_b256_t2_autograd_ms: 4.44626
    sac_b256_t2_pytorch_ms: 4.79555
    sac_b256_t2_fused_over_pytorch: 0.550042
    sac_b256_t2_fused_percent_of_sgemm_bound: 97.2398
    sac_b256_t2_side_by_side_bound_ms: 1.90275
    sac_b256_t2_fused_percent_of_side_by_side_bound: 72.1353
    sac_b512_t1_sgemm_gflops: 207.945
    sac_b512_t1_bound_ms: 7.38358
    sac_b512_t1_fused_ms: 8.49528
    sac_b512_t1_autograd_ms: 11.1127
    sac_b512_t1_pytorch_ms: 11.9053
    sac_b512_t1_fused_over_pytorch: 0.713568
    sac_b512_t1_fused_percent_of_sgemm_bound: 86.9139
    sac_b512_t1_side_by_side_bound_ms: 7.38358
    sac_b512_t1_fused_percent_of_side_by_side_bound: 86.9139
    sac_b512_t2_sgemm_gflops: 322.448
    sac_b512_t2_bound_ms: 4.76163
    sac_b512_t2_fused_ms: 5.18333
    sac_b512_t2_autograd_ms: 9.8245
    sac_b512_t2_pytorch_ms: 8.6991
    sac_b512_t2_fused_over_pytorch: 0.595847
    sac_b512_t2_fused_percent_of_sgemm_bound: 91.8643
    sac_b512_t2_side_by_side_bound_ms: 3.69179
    sac_b512_t2_fused_percent_of_side_by_side_bound: 71.2243
    ipmd_every1_t1_fused_ms: 11.5733
    ipmd_every1_t1_autograd_ms: 15.0394
    ipmd_every1_t1_pytorch_ms: 16.3722
    ipmd_every1_t1_fused_over_pytorch: 0.706887
    ipmd_every1_t2_fused_ms: 7.05996
    ipmd_every1_t2_autograd_ms: 10.3114
    ipmd_every1_t2_pytorch_ms: 11.0651
    ipmd_every1_t2_fused_over_pytorch: 0.638036
    ipmd_every10_t1_fused_ms: 9.05687
    ipmd_every10_t1_autograd_ms: 11.6888
    ipmd_every10_t1_pytorch_ms: 12.5026
    ipmd_every10_t1_fused_over_pytorch: 0.724396
    ipmd_every10_t2_fused_ms: 5.42384
    ipmd_every10_t2_autograd_ms: 8.4551
    ipmd_every10_t2_pytorch_ms: 9.96525
    ipmd_every10_t2_fused_over_pytorch: 0.544275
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
    e2e_fused_batch256_bound_samples_per_s: "samples/s"
    e2e_fused_batch256_measured_samples_per_s: "samples/s"
    e2e_fused_batch256_percent_of_bound: "% (aim >= 90)"
    sac_b256_t1_sgemm_gflops: "GFLOP/s"
    sac_b256_t1_bound_ms: "ms"
    sac_b256_t1_fused_ms: "ms (median)"
    sac_b256_t1_autograd_ms: "ms (median)"
    sac_b256_t1_pytorch_ms: "ms (median)"
    sac_b256_t1_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b256_t1_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b256_t1_side_by_side_bound_ms: "ms (threads x the one-thread sgemm rate)"
    sac_b256_t1_fused_percent_of_side_by_side_bound: "%"
    sac_b256_t2_sgemm_gflops: "GFLOP/s"
    sac_b256_t2_bound_ms: "ms"
    sac_b256_t2_fused_ms: "ms (median)"
    sac_b256_t2_autograd_ms: "ms (median)"
    sac_b256_t2_pytorch_ms: "ms (median)"
    sac_b256_t2_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b256_t2_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b256_t2_side_by_side_bound_ms: "ms (threads x the one-thread sgemm rate)"
    sac_b256_t2_fused_percent_of_side_by_side_bound: "%"
    sac_b512_t1_sgemm_gflops: "GFLOP/s"
    sac_b512_t1_bound_ms: "ms"
    sac_b512_t1_fused_ms: "ms (median)"
    sac_b512_t1_autograd_ms: "ms (median)"
    sac_b512_t1_pytorch_ms: "ms (median)"
    sac_b512_t1_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b512_t1_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b512_t1_side_by_side_bound_ms: "ms (threads x the one-thread sgemm rate)"
    sac_b512_t1_fused_percent_of_side_by_side_bound: "%"
    sac_b512_t2_sgemm_gflops: "GFLOP/s"
    sac_b512_t2_bound_ms: "ms"
    sac_b512_t2_fused_ms: "ms (median)"
    sac_b512_t2_autograd_ms: "ms (median)"
    sac_b512_t2_pytorch_ms: "ms (median)"
    sac_b512_t2_fused_over_pytorch: "x (aim <= 0.75)"
    sac_b512_t2_fused_percent_of_sgemm_bound: "% (aim >= 70)"
    sac_b512_t2_side_by_side_bound_ms: "ms (threads x the one-thread sgemm rate)"
    sac_b512_t2_fused_percent_of_side_by_side_bound: "%"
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
    blas: "OpenBLAS, SkylakeX kernels (OPENBLAS_CORETYPE=SKYLAKEX)"
    reference: "/usr/bin/python3, torch 1.13.0a0"
