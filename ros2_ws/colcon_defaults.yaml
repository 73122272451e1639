# colcon finds the sources through base-paths (sources stay in top-level src/ and sim/).
# Paths are relative to this file's directory, ros2_ws/.
build:
  base-paths: ["../src", "../sim"]
  build-base: build
  install-base: install
test:
  base-paths: ["../src", "../sim"]
  build-base: build
  install-base: install
list:
  base-paths: ["../src", "../sim"]
