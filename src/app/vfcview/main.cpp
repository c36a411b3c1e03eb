// vfcview entry point: parses the command line and hands over to the chosen mode.
#include "app/vfcview/cli.h"

int main(int argc, char** argv) { return vfc::runCli(argc, argv); }
