bench_record_v1:
  bench: "bench_sac"
  command: "./catkin_ws/devel/lib/cassie_irl/bench_sac --reference --updates 400 --rounds 8 --out docs/bench/bench_sac_reference_rerun.yaml"
  commit: "36524ac"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-24T14:43:15Z"
  load_before: 0.8
  load_after: 1.18
  figures:
    sac_b256_t1_sgemm_gflops: 105.059
    sac_b256_t1_bound_ms: 7.30721
    sac_b256_t1_fused_ms: 7.72889
    sac_b256_t1_autograd_ms: 10.4559
    sac_b256_t1_pytorch_ms: 11.4788
    sac_b256_t1_fused_over_pytorch: 0.673319
    sac_b256_t1_fused_percent_of_sgemm_bound: 94.5442
    sac_b256_t1_side_by_side_bound_ms: 7.30721
    sac_b256_t1_fused_percent_of_side_by_side_bound: 94.5442
    sac_b256_t2_sgemm_gflops: 176.308
    sac_b256_t2_bound_ms: 4.35424
    sac_b256_t2_fused_ms: 4.52196
    sac_b256_t2_autograd_ms: 7.7853
    sac_b256_t2_pytorch_ms: 7.2302
    sac_b256_t2_fused_over_pytorch: 0.625427
    sac_b256_t2_fused_percent_of_sgemm_bound: 96.2908
    sac_b256_t2_side_by_side_bound_ms: 3.65361
    sac_b256_t2_fused_percent_of_side_by_side_bound: 80.7969
    sac_b512_t1_sgemm_gflops: 108.733
    sac_b512_t1_bound_ms: 14.1206
    sac_b512_t1_fused_ms: 14.5994
    sac_b512_t1_autograd_ms: 18.8101
    sac_b512_t1_pytorch_ms: 20.194
    sac_b512_t1_fused_over_pytorch: 0.722958
    sac_b512_t1_fused_percent_of_sgemm_bound: 96.7202
    sac_b512_t1_side_by_side_bound_ms: 14.1206
    sac_b512_t1_fused_percent_of_side_by_side_bound: 96.7202
    sac_b512_t2_sgemm_gflops: 166.261
    sac_b512_t2_bound_ms: 9.23473
    sac_b512_t2_fused_ms: 8.54315
    sac_b512_t2_autograd_ms: 12.7639
    sac_b512_t2_pytorch_ms: 13.7867
    sac_b512_t2_fused_over_pytorch: 0.619666
    sac_b512_t2_fused_percent_of_sgemm_bound: 108.095
    sac_b512_t2_side_by_side_bound_ms: 7.06029
    sac_b512_t2_fused_percent_of_side_by_side_bound: 82.6426
    ipmd_every1_t1_fused_ms: 20.0682
    ipmd_every1_t1_autograd_ms: 25.7395
    ipmd_every1_t1_pytorch_ms: 27.9581
    ipmd_every1_t1_fused_over_pytorch: 0.717793
    ipmd_every1_t2_fused_ms: 11.6044
    ipmd_every1_t2_autograd_ms: 16.331
    ipmd_every1_t2_pytorch_ms: 17.7305
    ipmd_every1_t2_fused_over_pytorch: 0.654491
    ipmd_every10_t1_fused_ms: 15.6914
    ipmd_every10_t1_autograd_ms: 20.1257
    ipmd_every10_t1_pytorch_ms: 21.3633
    ipmd_every10_t1_fused_over_pytorch: 0.734502
    ipmd_every10_t2_fused_ms: 8.74587
    ipmd_every10_t2_autograd_ms: 12.466
    ipmd_every10_t2_pytorch_ms: 14.015
    ipmd_every10_t2_fused_over_pytorch: 0.624037
  units:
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
