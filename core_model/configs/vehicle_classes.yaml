# Anchors per vehicle class of the scenarios' vTypes (issue 16): passenger cars and vans
# share the first size (a van's IoU with it is 0.78), trucks and buses the second (their
# IoU with a car anchor is ~0.21, below any positive threshold). Each size at 0 and 90 deg:
# 4 anchors per cell. Checkpoints trained with it need this file (their shape records
# anchors_per_cell 4).
detection:
  anchor_sizes: [[4.5, 1.8, 1.5, -1.15], [12.0, 2.5, 3.4, -0.2]]
