# Differential CI gate for a half-edge mesh library, with topofuzz (copy to
# .github/workflows/ in the library's repository and adjust the three paths below).
#
# It builds topofuzz, installs it as a CMake package, builds the library's adapter project
# against it (an adapter plugin, one *.so, like topofuzz/examples/tinymesh-adapter), runs
# `topofuzz diff --adapter` for a set time, fails the job on any finding and keeps the shrunk
# reproducers (each with the command that replays it) as artifacts. Add
# `--policy your-findings-policy.json` after the four arguments to classify known findings,
# and `--baseline findings/index.json` of an earlier run to fail only on new ones.
# topofuzz's own CI runs the same script on its example adapter.
name: topofuzz differential gate
on: [push, pull_request]
jobs:
  diff:
    runs-on: ubuntu-latest
    container: debian:bookworm
    steps:
      - uses: actions/checkout@v4            # the library, with its adapter in ./topofuzz-adapter
      - name: Fetch topofuzz
        run: |
          apt-get update && apt-get install -y git
          git clone --depth 1 https://example.org/topofuzz.git topofuzz   # where you keep topofuzz
      - name: Install dependencies (Debian packages)
        run: topofuzz/scripts/install-deps.sh
      - name: Build topofuzz
        run: |
          cmake -S topofuzz --preset release -DTOPOFUZZ_BUILD_TESTS=OFF
          cmake --build topofuzz/build/release
      - name: Differential campaign (fails on any finding)
        run: topofuzz/scripts/diff-gate.sh topofuzz/build/release topofuzz-adapter 120 findings
      - name: Keep the reproducers
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: topofuzz-findings
          path: findings/
