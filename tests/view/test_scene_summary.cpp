// What `kinegen view` says of the page it wrote (view/scene.hpp: scene_summary).
#include <gtest/gtest.h>

#include "kinegen/registry/registry.hpp"
#include "kinegen/view/scene.hpp"

namespace {

using namespace kinegen;

TEST(SceneSummary, SaysTheArmAndWhatIsDrawn) {
  view::Scene scene = view::scene_of(load_robot("ur5")->model());
  scene.notes = {"a note"};
  EXPECT_EQ(view::scene_summary(scene, "out/index.html", 2048), "wrote out/index.html (2 KB): ur5, 6 joints\n  a note\n");
  scene.points.resize(3);
  EXPECT_NE(view::scene_summary(scene, "p", 0).find(", 3 measured points"), std::string::npos);
}

}  // namespace
