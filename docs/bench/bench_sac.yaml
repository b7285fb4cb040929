bench_record_v1:
  bench: "bench_sac"
  command: "./catkin_ws/devel/lib/cassie_irl/bench_sac --updates 400 --rounds 8 --out docs/bench/bench_sac.yaml"
  commit: "18948e2"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-24T14:00:14Z"
  load_before: 1.13
  load_after: 1.35
  figures:
    sgemm_512x256x256_gflops: 121.595
    sac_update_fused_ms: 12.8797
    ipmd_update_fused_every1_ms: 17.8186
    ipmd_update_fused_every10_ms: 13.8441
    sac_update_autograd_ms: 15.9618
    ipmd_update_autograd_every1_ms: 20.9875
    ipmd_update_autograd_every10_ms: 16.8018
    torch_policy_inference_batch1_us: 30.5121
    sequential_e2e_samples_per_s: 275.271
    e2e_fused_bound_samples_per_s: 304.616
    e2e_fused_measured_samples_per_s: 314.142
    e2e_fused_percent_of_bound: 103.127
    e2e_autograd_bound_samples_per_s: 251.432
    e2e_autograd_measured_samples_per_s: 257.964
    e2e_autograd_percent_of_bound: 102.598
    e2e_fused_batch256_bound_samples_per_s: 613.544
    e2e_fused_batch256_measured_samples_per_s: 627.246
    e2e_fused_batch256_percent_of_bound: 102.233
    sac_b256_t1_sgemm_gflops: 120.808
    sac_b256_t1_bound_ms: 6.35464
    sac_b256_t1_fused_ms: 6.33138
    sac_b256_t1_autograd_ms: 8.29253
    sac_b256_t1_pytorch_ms: 8.8577
    sac_b256_t1_fused_over_pytorch: 0.714788
    sac_b256_t1_fused_percent_of_sgemm_bound: 100.367
    sac_b256_t1_side_by_side_bound_ms: 6.35464
    sac_b256_t1_fused_percent_of_side_by_side_bound: 100.367
    sac_b256_t2_sgemm_gflops: 217.117
    sac_b256_t2_bound_ms: 3.53583
    sac_b256_t2_fused_ms: 3.60277
    sac_b256_t2_autograd_ms: 5.4365
    sac_b256_t2_pytorch_ms: 5.97485
    sac_b256_t2_fused_over_pytorch: 0.602989
    sac_b256_t2_fused_percent_of_sgemm_bound: 98.142
    sac_b256_t2_side_by_side_bound_ms: 3.17732
    sac_b256_t2_fused_percent_of_side_by_side_bound: 88.1911
    sac_b512_t1_sgemm_gflops: 122.649
    sac_b512_t1_bound_ms: 12.5184
    sac_b512_t1_fused_ms: 12.5154
    sac_b512_t1_autograd_ms: 15.7308
    sac_b512_t1_pytorch_ms: 16.2717
    sac_b512_t1_fused_over_pytorch: 0.769154
    sac_b512_t1_fused_percent_of_sgemm_bound: 100.024
    sac_b512_t1_side_by_side_bound_ms: 12.5184
    sac_b512_t1_fused_percent_of_side_by_side_bound: 100.024
    sac_b512_t2_sgemm_gflops: 224.489
    sac_b512_t2_bound_ms: 6.83942
    sac_b512_t2_fused_ms: 6.91355
    sac_b512_t2_autograd_ms: 9.68196
    sac_b512_t2_pytorch_ms: 9.97155
    sac_b512_t2_fused_over_pytorch: 0.693328
    sac_b512_t2_fused_percent_of_sgemm_bound: 98.9278
    sac_b512_t2_side_by_side_bound_ms: 6.25922
    sac_b512_t2_fused_percent_of_side_by_side_bound: 90.5355
    ipmd_every1_t1_fused_ms: 17.9871
    ipmd_every1_t1_autograd_ms: 22.8838
    ipmd_every1_t1_pytorch_ms: 24.2251
    ipmd_every1_t1_fused_over_pytorch: 0.742499
    ipmd_every1_t2_fused_ms: 10.1895
    ipmd_every1_t2_autograd_ms: 13.9667
    ipmd_every1_t2_pytorch_ms: 14.9345
    ipmd_every1_t2_fused_over_pytorch: 0.682276
    ipmd_every10_t1_fused_ms: 14.2209
    ipmd_every10_t1_autograd_ms: 17.9591
    ipmd_every10_t1_pytorch_ms: 18.9783
    ipmd_every10_t1_fused_over_pytorch: 0.749324
    ipmd_every10_t2_fused_ms: 7.76658
    ipmd_every10_t2_autograd_ms: 10.8718
    ipmd_every10_t2_pytorch_ms: 11.5634
    ipmd_every10_t2_fused_over_pytorch: 0.671652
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
    blas: "OpenBLAS, Haswell kernels (OPENBLAS_CORETYPE=Haswell)"
    reference: "/usr/bin/python3, torch 1.13.0a0"
