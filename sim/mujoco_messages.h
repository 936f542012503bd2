#pragma once
// MuJoCo's messages, which it would otherwise append to MUJOCO_LOG.TXT in the working folder:
// - warnings (mju_user_warning) go to stderr, labelled with the run the thread is simulating;
//   a run's own record is mjData.warning[] (World::mujoco_warnings), which parallel runs cannot
//   mix up as they could a process-wide callback;
// - errors (mju_user_error, which must not return) inside call_catching_mujoco_errors become a
//   MujocoError thrown there. As MuJoCo's Python bindings do, the handler longjmps back out of
//   MuJoCo's C frames and the exception is thrown from C++ (throwing through C frames is
//   undefined behaviour). An error anywhere else is printed and ends the process with exit 1.

#include <csetjmp>
#include <stdexcept>
#include <string>

namespace ltsim::sim {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the handlers, once per process; World and the model loader call it.
void install_mujoco_message_handlers();

// The label this thread's warnings carry on stderr while the object lives.
class MujocoMessageLabel {
 public:
  explicit MujocoMessageLabel(std::string label);
  ~MujocoMessageLabel();
  MujocoMessageLabel(const MujocoMessageLabel&) = delete;
  MujocoMessageLabel& operator=(const MujocoMessageLabel&) = delete;

 private:
  std::string previous_;
};

namespace detail {
std::jmp_buf*& error_jump();    // this thread's innermost call_catching_mujoco_errors
std::string last_error_text();  // the message the error handler kept before its longjmp
}  // namespace detail

// Runs `call`, which must only call MuJoCo on plain data: no C++ object with a destructor may be
// created inside it, since a longjmp skips destructors.
template <class Call>
void call_catching_mujoco_errors(Call&& call) {
  std::jmp_buf jump;
  std::jmp_buf* const outer = detail::error_jump();
  detail::error_jump() = &jump;
  if (setjmp(jump) == 0) {
    call();
    detail::error_jump() = outer;
    return;
  }
  detail::error_jump() = outer;
  throw MujocoError("MuJoCo error: " + detail::last_error_text());
}

}  // namespace ltsim::sim
