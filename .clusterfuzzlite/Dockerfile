FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y cmake ninja-build libfmt-dev python3
COPY . $SRC/topofuzz
WORKDIR $SRC/topofuzz
COPY .clusterfuzzlite/build.sh $SRC/
