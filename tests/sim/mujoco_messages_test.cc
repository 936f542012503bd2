#include "sim/mujoco_messages.h"

#include <climits>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/robot_model.h"

namespace ltsim::sim {
namespace {

// mj_stackAlloc raises mju_error when the request exceeds mjData's stack: the error comes back
// as an exception, and MuJoCo can be called again afterwards.
TEST(CallCatchingMujocoErrors, AnMjuErrorBecomesAnException) {
  const ModelPtr model = load_model_file(default_scene_path());
  mjData* data = mj_makeData(model.get());
  try {
    call_catching_mujoco_errors([data] { mj_stackAlloc(data, INT_MAX / 16); });
    ADD_FAILURE() << "no error";
  } catch (const MujocoError& e) {
    // MuJoCo 2.2.2 says "Stack overflow".
    EXPECT_EQ(std::string(e.what()).rfind("MuJoCo error: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
  }
  const mjModel* m = model.get();
  EXPECT_NO_THROW(call_catching_mujoco_errors([m, data] { mj_forward(m, data); }));
  mj_deleteData(data);
}

TEST(CallCatchingMujocoErrors, NestedCallsRestoreTheOuterHandler) {
  install_mujoco_message_handlers();
  try {
    call_catching_mujoco_errors([] {
      // An inner call that returns normally leaves the outer one in charge.
      call_catching_mujoco_errors([] {});
      mju_error("outer");
    });
    ADD_FAILURE() << "no error";
  } catch (const MujocoError& e) {
    EXPECT_STREQ(e.what(), "MuJoCo error: outer");
  }
}

}  // namespace
}  // namespace ltsim::sim
