// The comms task on core 0: about every millisecond, one step of the core's comms task body
// (runtime/comms_task.h: battery, link, parameters, video, LED, storage, console).
#include "drone.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

void comms_task(void* arg) {
  Drone& d = *static_cast<Drone*>(arg);
  for (;;) {
    d.comms->step(d.clock.now_us());
    vTaskDelay(1);
  }
}

}  // namespace swiftlet::firmware
