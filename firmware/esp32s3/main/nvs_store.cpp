#include "nvs_store.h"

#include "nvs.h"
#include "nvs_flash.h"
#include "swiftlet/params/parameter_blob.h"

namespace swiftlet::firmware {

namespace {
constexpr const char* kNamespace = "swiftlet";
}

bool NvsStore::open() {
  esp_err_t e = nvs_flash_init();
  if (e == ESP_ERR_NVS_NO_FREE_PAGES || e == ESP_ERR_NVS_NEW_VERSION_FOUND) {
    nvs_flash_erase();  // the partition is from another layout: start again (re-pair)
    e = nvs_flash_init();
  }
  if (e != ESP_OK) return false;
  nvs_handle_t h = 0;
  if (nvs_open(kNamespace, NVS_READWRITE, &h) != ESP_OK) return false;
  handle_ = h;
  open_ = true;
  return true;
}

bool NvsStore::load_key(link::PairingKey& key) {
  std::size_t size = key.size();
  return open_ && nvs_get_blob(handle_, "link_key", key.data(), &size) == ESP_OK &&
         size == key.size();
}

bool NvsStore::save_key(const link::PairingKey& key) {
  return open_ && nvs_set_blob(handle_, "link_key", key.data(), key.size()) == ESP_OK &&
         nvs_commit(handle_) == ESP_OK;
}

std::uint32_t NvsStore::next_boot_count() {
  std::uint32_t n = 0;
  if (!open_) return 0;
  nvs_get_u32(handle_, "boots", &n);  // absent on the first boot: 0
  ++n;
  nvs_set_u32(handle_, "boots", n);
  nvs_commit(handle_);
  return n;
}

int NvsStore::load_parameters(ParameterTable& table) {
  static std::uint8_t blob[kParameterBlobCapacity + 512];  // room for a newer firmware's extras
  std::size_t size = sizeof blob;
  if (!open_ || nvs_get_blob(handle_, "params", blob, &size) != ESP_OK) return 0;
  const ParameterRestore r = decode_parameters(blob, size, table);
  return r.valid ? r.restored : 0;
}

bool NvsStore::save_parameters(const ParameterTable& table) {
  static std::uint8_t blob[kParameterBlobCapacity];
  const std::size_t size = encode_parameters(table, blob, sizeof blob);
  return open_ && size > 0 && nvs_set_blob(handle_, "params", blob, size) == ESP_OK &&
         nvs_commit(handle_) == ESP_OK;
}

}  // namespace swiftlet::firmware
