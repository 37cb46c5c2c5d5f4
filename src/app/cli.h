#pragma once
// The shaker command line: run, validate, bench, report. Exit codes: 0 ok, 1 internal error,
// 2 bad input, 3 numerical failure detected.

namespace shaker {

enum ExitCode { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitNumerical = 3 };

int cli_main(int argc, char** argv);

}  // namespace shaker
