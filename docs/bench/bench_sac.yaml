bench_record_v1:
  bench: "bench_sac"
  command: "catkin_ws/devel/lib/cassie_irl/bench_sac --updates 400 --rounds 8 --out docs/bench/bench_sac.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:29:24Z"
  load_before: 2.14
  load_after: 1.48
  figures:
    sgemm_512x256x256_gflops: 98.8298
    sac_update_fused_ms: 17.6148
    ipmd_update_fused_every1_ms: 24.339
    ipmd_update_fused_every10_ms: 18.8124
    sac_update_autograd_ms: 19.8111
    ipmd_update_autograd_every1_ms: 27.6628
    ipmd_update_autograd_every10_ms: 21.854
    torch_policy_inference_batch1_us: 37.4947
    sequential_e2e_samples_per_s: 207.635
    e2e_fused_bound_samples_per_s: 252.488
    e2e_fused_measured_samples_per_s: 233.175
    e2e_fused_percent_of_bound: 92.3508
    e2e_autograd_bound_samples_per_s: 189.405
    e2e_autograd_measured_samples_per_s: 188.681
    e2e_autograd_percent_of_bound: 99.6177
    sac_b256_t1_sgemm_gflops: 97.8575
    sac_b256_t1_bound_ms: 8.14901
    sac_b256_t1_fused_ms: 9.43324
    sac_b256_t1_autograd_ms: 12.6557
    sac_b256_t1_pytorch_ms: 12.1943
    sac_b256_t1_fused_over_pytorch: 0.773578
    sac_b256_t1_fused_percent_of_sgemm_bound: 86.3861
    sac_b256_t2_sgemm_gflops: 142.454
    sac_b256_t2_bound_ms: 5.59789
    sac_b256_t2_fused_ms: 8.22686
    sac_b256_t2_autograd_ms: 11.2313
    sac_b256_t2_pytorch_ms: 12.1561
    sac_b256_t2_fused_over_pytorch: 0.676771
    sac_b256_t2_fused_percent_of_sgemm_bound: 68.044
    sac_b512_t1_sgemm_gflops: 98.7762
    sac_b512_t1_bound_ms: 16.1464
    sac_b512_t1_fused_ms: 17.6791
    sac_b512_t1_autograd_ms: 22.3162
    sac_b512_t1_pytorch_ms: 22.822
    sac_b512_t1_fused_over_pytorch: 0.774652
    sac_b512_t1_fused_percent_of_sgemm_bound: 91.3308
    sac_b512_t2_sgemm_gflops: 145.76
    sac_b512_t2_bound_ms: 10.9418
    sac_b512_t2_fused_ms: 13.8019
    sac_b512_t2_autograd_ms: 17.2726
    sac_b512_t2_pytorch_ms: 19.4154
    sac_b512_t2_fused_over_pytorch: 0.710872
    sac_b512_t2_fused_percent_of_sgemm_bound: 79.2777
    ipmd_every1_t1_fused_ms: 24.3985
    ipmd_every1_t1_autograd_ms: 29.5141
    ipmd_every1_t1_pytorch_ms: 32.3465
    ipmd_every1_t1_fused_over_pytorch: 0.754285
    ipmd_every1_t2_fused_ms: 20.6552
    ipmd_every1_t2_autograd_ms: 24.825
    ipmd_every1_t2_pytorch_ms: 25.3321
    ipmd_every1_t2_fused_over_pytorch: 0.815377
    ipmd_every10_t1_fused_ms: 18.714
    ipmd_every10_t1_autograd_ms: 23.4284
    ipmd_every10_t1_pytorch_ms: 23.7974
    ipmd_every10_t1_fused_over_pytorch: 0.786387
    ipmd_every10_t2_fused_ms: 14.9318
    ipmd_every10_t2_autograd_ms: 18.5226
    ipmd_every10_t2_pytorch_ms: 19.8664
    ipmd_every10_t2_fused_over_pytorch: 0.751611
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
