format: cassie_irl_checkpoint_v1
step: 12000
files:
  checkpoint.pt: {size: 28, crc32: 692628186}
  learner_state.yaml: {size: 25, crc32: 3133835933}
  replay.bin: {size: 23, crc32: 1945599831}
