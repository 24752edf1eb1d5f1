// The console task: lines from the serial console (USB or UART, whatever ESP-IDF's console is),
// parsed by the core's parse_console_line and handed to the comms task. getchar() does not block
// on the default console driver, so the task polls every 20 ms. Lines longer than the buffer are
// dropped whole.
#include <cstdio>

#include "drone.h"
#include "freertos/FreeRTOS.h"
#include "freertos/task.h"

namespace swiftlet::firmware {

void console_task(void* arg) {
  Drone& d = *static_cast<Drone*>(arg);
  char line[160];
  std::size_t n = 0;
  bool overflow = false;
  for (;;) {
    const int c = getchar();
    if (c == EOF) {
      vTaskDelay(pdMS_TO_TICKS(20));
      continue;
    }
    if (c == '\n' || c == '\r') {
      if (!overflow && n > 0) d.console.push(link::parse_console_line(line, n));
      n = 0;
      overflow = false;
      continue;
    }
    if (n < sizeof line)
      line[n++] = static_cast<char>(c);
    else
      overflow = true;
  }
}

}  // namespace swiftlet::firmware
