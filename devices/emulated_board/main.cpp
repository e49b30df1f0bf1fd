// headscan-emulated-board: the robot's Arduino board on a pseudo-terminal,
// for trying the host side by hand or from other tests. Prints the device
// path, then takes fault commands on stdin, one a line:
//   corrupt N | drop N | stall SECONDS | disconnect SECONDS | protocol N | quit
// and runs until "quit", SIGINT or SIGTERM.

#include <poll.h>
#include <unistd.h>
#include <csignal>
#include <iostream>
#include <sstream>
#include <string>

#include "devices/emulated_board/emulated_board.h"
#include "engine/core/error.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
  g_stop = 1;
}

int usage() {
  std::cerr
      << "usage: headscan-emulated-board [--link PATH] [--protocol N] [--seed N] [--run-s S]\n"
         "                              [--watchdog-s S] [--reset-on-reconnect]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  using headscan::emulated::EmulatedBoard;
  headscan::emulated::EmulatedBoardOptions opt;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--link")
        opt.link_path = value();
      else if (a == "--protocol")
        opt.protocol_version = std::stoi(value());
      else if (a == "--seed")
        opt.seed = std::stoull(value());
      else if (a == "--run-s")
        opt.run_s = std::stod(value());
      else if (a == "--watchdog-s")
        opt.watchdog_s = std::stod(value());
      else if (a == "--reset-on-reconnect")
        opt.reset_on_reconnect = true;
      else if (a == "--help" || a == "-h")
        return usage(), 0;
      else
        throw std::invalid_argument("unknown option " + a);
    }
  } catch (const std::exception& e) {
    std::cerr << "headscan-emulated-board: " << e.what() << "\n";
    return usage();
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    EmulatedBoard board(opt);
    std::cout << board.devicePath() << std::endl;
    bool stdin_open = true;
    std::string line;
    while (!g_stop) {
      pollfd p{0, POLLIN, 0};
      if (!stdin_open || ::poll(&p, 1, 100) <= 0) {
        if (!stdin_open) ::usleep(100000);
        continue;
      }
      if (!std::getline(std::cin, line)) {
        stdin_open = false;  // run on until a signal, e.g. started with </dev/null
        continue;
      }
      std::istringstream in(line);
      std::string cmd;
      double v = 0;
      in >> cmd >> v;
      if (cmd == "quit")
        break;
      else if (cmd == "corrupt")
        board.corruptFrames(static_cast<int>(v));
      else if (cmd == "drop")
        board.dropFrames(static_cast<int>(v));
      else if (cmd == "stall")
        board.stall(v);
      else if (cmd == "disconnect")
        board.disconnect(v);
      else if (cmd == "protocol")
        board.setProtocolVersion(static_cast<int>(v));
      else if (!cmd.empty())
        std::cerr << "unknown command: " << cmd << "\n";
      std::cout << (board.motorsRunning() ? "running" : "halted") << std::endl;
    }
  } catch (const headscan::InputError& e) {
    std::cerr << "headscan-emulated-board: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
