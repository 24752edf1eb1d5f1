## ESP-IDF component manager: the camera driver (OV5640, OV2640, OV3660 and others).
dependencies:
  idf: ">=5.2"
  espressif/esp32-camera: "^2.0.0"
