#include "wifi.h"

#include <cstring>

#include "esp_event.h"
#include "esp_log.h"
#include "esp_mac.h"
#include "esp_netif.h"
#include "esp_wifi.h"
#include "sdkconfig.h"
#include "swiftlet/link/pairing.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kTag = "wifi";

#if CONFIG_SWIFTLET_WIFI_STA
void on_disconnect(void*, esp_event_base_t, int32_t, void*) { esp_wifi_connect(); }  // keep trying
#endif

void copy_field(std::uint8_t* field, std::size_t capacity, const char* text) {
  std::strncpy(reinterpret_cast<char*>(field), text, capacity);
}
}  // namespace

bool start_wifi(const link::MessageAuthenticator& mac) {
  if (esp_netif_init() != ESP_OK) return false;
  if (esp_event_loop_create_default() != ESP_OK) return false;
  wifi_init_config_t init = WIFI_INIT_CONFIG_DEFAULT();
  wifi_config_t config{};
#if CONFIG_SWIFTLET_WIFI_STA
  esp_netif_create_default_wifi_sta();
  if (esp_wifi_init(&init) != ESP_OK) return false;
  esp_event_handler_instance_register(WIFI_EVENT, WIFI_EVENT_STA_DISCONNECTED, on_disconnect,
                                      nullptr, nullptr);
  copy_field(config.sta.ssid, sizeof config.sta.ssid, CONFIG_SWIFTLET_WIFI_STA_SSID);
  copy_field(config.sta.password, sizeof config.sta.password, CONFIG_SWIFTLET_WIFI_STA_PASSWORD);
  esp_wifi_set_mode(WIFI_MODE_STA);
  esp_wifi_set_config(WIFI_IF_STA, &config);
  if (esp_wifi_start() != ESP_OK) return false;
  esp_wifi_connect();
  ESP_LOGI(kTag, "joining \"%s\"", CONFIG_SWIFTLET_WIFI_STA_SSID);
#else
  esp_netif_create_default_wifi_ap();
  if (esp_wifi_init(&init) != ESP_OK) return false;
  std::uint8_t ap_mac[6] = {};
  esp_read_mac(ap_mac, ESP_MAC_WIFI_SOFTAP);
  char ssid[14], password[17];
  link::wifi_ssid(ap_mac, ssid);
  link::wifi_password(mac, password);
  copy_field(config.ap.ssid, sizeof config.ap.ssid, ssid);
  config.ap.ssid_len = static_cast<std::uint8_t>(std::strlen(ssid));
  copy_field(config.ap.password, sizeof config.ap.password, password);
  config.ap.channel = CONFIG_SWIFTLET_WIFI_AP_CHANNEL;
  config.ap.max_connection = 2;  // the ground station, and a phone for the page
  config.ap.authmode = WIFI_AUTH_WPA2_PSK;
  esp_wifi_set_mode(WIFI_MODE_AP);
  esp_wifi_set_config(WIFI_IF_AP, &config);
  if (esp_wifi_start() != ESP_OK) return false;
  ESP_LOGI(kTag, "access point \"%s\", WPA2 password %s, drone at 192.168.4.1", ssid, password);
#endif
  esp_wifi_set_ps(WIFI_PS_NONE);
  return true;
}

}  // namespace swiftlet::firmware
