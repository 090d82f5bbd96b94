# The default (lite) config with the message's feature values in fp16 instead of int8:
# the wire-value row of the ratio sweep (scripts/protocol_eval.sh, weights/README.md).
compression:
  top_k: 0.9
  uniform: 0.9
  quant: fp16
