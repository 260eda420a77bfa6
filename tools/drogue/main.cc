#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"drogue: a tumbling forebody and a drogue parachute on an elastic tether"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
