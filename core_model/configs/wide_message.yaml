# Ablation of the message bottleneck (weights/README.md, "Why"): the lite grid with the
# message at the full feature width and grid (C' = C = 32, no strided stage), so only
# the spatial sampling (K x R) and fp16 remain of the compression. Four times the bytes
# of the default per message cell count, twice the channels.
network:
  message_channels: 32
  compressor_stride: 1
