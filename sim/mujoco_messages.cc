#include "sim/mujoco_messages.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <utility>

namespace ltsim::sim {
namespace {

thread_local std::string t_label;
thread_local std::jmp_buf* t_error_jump = nullptr;
// A fixed buffer: the handler runs inside MuJoCo and must not allocate before its longjmp.
thread_local char t_error_text[1024] = "";

void on_warning(const char* message) {
  // One fprintf per message so that lines from parallel runs do not interleave.
  if (t_label.empty()) {
    std::fprintf(stderr, "ltsim: MuJoCo warning: %s\n", message);
  } else {
    std::fprintf(stderr, "ltsim: MuJoCo warning (%s): %s\n", t_label.c_str(), message);
  }
}

void on_error(const char* message) {
  if (t_error_jump != nullptr) {
    std::snprintf(t_error_text, sizeof t_error_text, "%s", message);
    std::longjmp(*t_error_jump, 1);
  }
  std::fprintf(stderr, "ltsim: MuJoCo error: %s\n", message);
  std::_Exit(EXIT_FAILURE);
}

}  // namespace

void install_mujoco_message_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_warning;
    mju_user_error = on_error;
  });
}

MujocoMessageLabel::MujocoMessageLabel(std::string label) : previous_(std::exchange(t_label, std::move(label))) {}

MujocoMessageLabel::~MujocoMessageLabel() { t_label = std::move(previous_); }

namespace detail {

std::jmp_buf*& error_jump() { return t_error_jump; }

std::string last_error_text() { return t_error_text; }

}  // namespace detail

}  // namespace ltsim::sim
