services:
  demo:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    command: bash -c "source /opt/ros/jazzy/setup.bash && make demo"
  test:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    command: bash -c "source /opt/ros/jazzy/setup.bash && make test"
