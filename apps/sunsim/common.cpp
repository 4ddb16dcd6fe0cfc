// common.cpp — what several subcommands share: the stop signals of `run` and `campaign`, and 17-digit text.
#include <charconv>
#include <csignal>
#include <string>

#include "commands.hpp"

namespace sunsim {

volatile std::sig_atomic_t g_stop = 0;

namespace {
// The first signal asks the run (or campaign) to stop cleanly (temporaries removed, exit 128 + signal); a second
// one, if it does not react (a long integrator step), kills the process the default way.
extern "C" void on_stop_signal(int sig) {
  if (g_stop) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  g_stop = sig;
}
}  // namespace

void catch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

void append_17g(std::string& out, double v) {
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  out.append(buf, res.ptr);
}

std::string g17(double v) {
  std::string s;
  append_17g(s, v);
  return s;
}

}  // namespace sunsim
