#include "app/cli.h"

int main(int argc, char** argv) { return shaker::cli_main(argc, argv); }
