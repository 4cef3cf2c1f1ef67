#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz entry point: everything is in fuzz/oss-fuzz-build.sh.
"$SRC/topofuzz/fuzz/oss-fuzz-build.sh"
