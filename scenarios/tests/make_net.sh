#!/bin/sh
# Regenerates bridge.net.xml from the hand-written nodes and edges (run once; the
# result is committed so tests do not depend on netconvert's version).
cd "$(dirname "$0")" && netconvert --node-files bridge.nod.xml --edge-files bridge.edg.xml \
  --offset.disable-normalization true --no-turnarounds true -o bridge.net.xml
