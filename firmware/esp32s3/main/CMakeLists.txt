idf_component_register(
  SRCS app_main.cpp board.cpp control_task.cpp comms_task.cpp esp_battery.cpp esp_camera_source.cpp
       esp_i2c_bus.cpp esp_motors.cpp esp_spi_bus.cpp esp_system_port.cpp esp_udp.cpp nvs_store.cpp serial_console.cpp status_led.cpp wifi.cpp
  INCLUDE_DIRS .
  REQUIRES swiftlet_core
  LDFRAGMENTS linker.lf
  # espressif/esp32-camera comes from idf_component.yml, which adds it to this component.
  # The driver components by name: from IDF 6.0 the `driver` component no longer pulls them in
  # (v6.0.2 components/driver/CMakeLists.txt); each exists under this name from 5.4 on.
  PRIV_REQUIRES esp_driver_gpio esp_driver_gptimer esp_driver_i2c esp_driver_ledc esp_driver_rmt esp_driver_spi
                esp_adc esp_timer esp_wifi esp_netif esp_event nvs_flash lwip)
