#include "util/host_info.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

namespace shaker {

nlohmann::json host_info() {
  nlohmann::json h;
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      h["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) h["load_average"] = {load[0], load[1], load[2]};
  h["cores"] = std::thread::hardware_concurrency();
  return h;
}

}  // namespace shaker
