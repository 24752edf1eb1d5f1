## ESP-IDF component manager: the camera driver (OV5640, OV2640, OV3660 and others).
# ESP-IDF 5.4 to 6.0 (docs/firmware.md, "Supported ESP-IDF"): below 5.4 esp32-camera builds its
# legacy SCCB on the legacy I2C driver, which aborts at boot beside our i2c_master driver.
# esp32-camera 2.1.3 is the first to name IDF 6's split driver components (esp_driver_i2c, ...).
dependencies:
  idf: ">=5.4,<6.1"
  espressif/esp32-camera: "^2.1.3"
