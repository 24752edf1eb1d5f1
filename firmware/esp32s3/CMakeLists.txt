# Swiftlet for the ESP32-S3: the ESP-IDF project (v5.2 or later: the i2c_master driver).
#   idf.py set-target esp32s3 && idf.py build flash monitor
# The flight core is the component in components/swiftlet_core, built from ../../core: the same
# sources as the host tests and the simulator, not a copy.
cmake_minimum_required(VERSION 3.16)
include($ENV{IDF_PATH}/tools/cmake/project.cmake)
project(swiftlet)
