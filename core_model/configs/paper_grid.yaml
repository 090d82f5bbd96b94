# CORE on the paper's OPV2V grid: [-140.8, 140.8] x [-40, 40] m, 0.4 m cells
# (704 x 200). Network widths stay at the lite defaults unless set here.
method: core
threads: 2
bev:
  grid: {x_min_m: -140.8, x_max_m: 140.8, y_min_m: -40.0, y_max_m: 40.0, cell_m: 0.4}
  z_min_m: -3.0
  z_max_m: 1.0
  height_bins: 10
network:
  encoder_strides: [2, 1, 1]
  feature_channels: 32
  message_channels: 16
  compressor_stride: 2
compression:
  top_k: 0.9
  uniform: 0.9
  quant: fp16
