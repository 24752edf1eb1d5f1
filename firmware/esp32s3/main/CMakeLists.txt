idf_component_register(
  SRCS app_main.cpp board.cpp control_task.cpp comms_task.cpp esp_battery.cpp esp_camera_source.cpp
       esp_i2c_bus.cpp esp_motors.cpp esp_spi_bus.cpp esp_system_port.cpp esp_udp.cpp nvs_store.cpp serial_console.cpp status_led.cpp wifi.cpp
  INCLUDE_DIRS .
  REQUIRES swiftlet_core
  # espressif/esp32-camera comes from idf_component.yml, which adds it to this component.
  PRIV_REQUIRES driver esp_adc esp_timer esp_wifi esp_netif esp_event nvs_flash lwip)
