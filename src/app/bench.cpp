#include <iostream>
#include "app/commands.h"
#include "app/cli.h"
namespace shaker {
int command_bench(const BenchArgs&) { std::cerr << "bench: todo\n"; return kExitInternal; }
}
