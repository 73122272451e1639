# The same workspace on an apt-installed ROS 2 Jazzy (the "system ROS" path of scripts/setup.sh).
# Not built in this project's CI (no Docker engine there); keep it in step with the Makefile.
#   docker compose -f docker/compose.yaml run --rm demo
FROM ros:jazzy

ENV DEBIAN_FRONTEND=noninteractive MUJOCO_GL=egl
RUN apt-get update && apt-get install -y --no-install-recommends \
      python3-venv python3-pip python3-colcon-common-extensions \
      ros-jazzy-launch-testing-ros ros-jazzy-ros2launch ros-jazzy-rmw-fastrtps-cpp \
      libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 cmake ninja-build g++ make \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /hrrt
COPY . /hrrt
# ROS comes from /opt/ros/jazzy; the venv (with system site packages) adds only the rest.
RUN bash -c "source /opt/ros/jazzy/setup.bash && PYTHON=python3 make setup"

CMD ["bash", "-c", "source /opt/ros/jazzy/setup.bash && make demo"]
