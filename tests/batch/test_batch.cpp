// Batch inputs (naming, shards, hashes) and the hand frames; the runs themselves are tested
// through the CLI in python/tests/test_batch.py.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "quadgrasp/batch/batch.hpp"
#include "quadgrasp/core/error.hpp"
#include "quadgrasp/gripper/hand_frame.hpp"
#include "quadgrasp/gripper/load.hpp"
#include "test_support.hpp"

namespace quadgrasp {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p, const std::string& text = "x") {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(BatchInputs, FoldersListsAndGlobsGiveSortedUniqueNames) {
  const fs::path dir = testing::temp_dir("batch_inputs");
  fs::remove_all(dir);
  touch(dir / "a" / "scan.stl");
  touch(dir / "b" / "scan.stl");
  touch(dir / "b" / "scan.ply");
  touch(dir / "b" / "notes.md");  // not a mesh extension: ignored inside folders
  touch(dir / "list.txt",
        "# the same file twice, relative to the list\na/scan.stl\n\n b/scan.ply \n");
  const std::vector<BatchInput> inputs =
      collect_batch_inputs({(dir / "a").string(), (dir / "b").string(), (dir / "list.txt").string(),
                            (dir / "*" / "scan.stl").string()});
  ASSERT_EQ(inputs.size(), 3u);  // a/scan.stl, b/scan.ply, b/scan.stl, each once
  EXPECT_EQ(inputs[0].name, "a__scan");
  EXPECT_EQ(inputs[1].name, "b__scan_ply");  // b/scan.* collide: the extension is kept
  EXPECT_EQ(inputs[2].name, "b__scan_stl");
  EXPECT_THROW(collect_batch_inputs({(dir / "missing").string()}), InputError);
  EXPECT_THROW(collect_batch_inputs({(dir / "*.none").string()}), InputError);
}

TEST(BatchInputs, ShardsPartitionTheInputs) {
  std::vector<BatchInput> inputs;
  for (int i = 0; i < 11; ++i) {
    BatchInput in{"f", "n"};  // appended, not operator+ (a GCC 12 -Wrestrict false positive)
    in.path += std::to_string(i);
    in.name += std::to_string(i);
    inputs.push_back(in);
  }
  for (int count : {1, 2, 3, 11, 12}) {
    std::multiset<std::string> seen;
    for (int index = 0; index < count; ++index)
      for (const BatchInput& in : shard_inputs(inputs, index, count)) seen.insert(in.name);
    EXPECT_EQ(seen.size(), inputs.size()) << count;
    for (const BatchInput& in : inputs) EXPECT_EQ(seen.count(in.name), 1u) << count;
  }
  EXPECT_EQ(parse_shard("1/4"), std::make_pair(1, 4));
  for (const char* bad : {"4/4", "-1/2", "1", "a/b", "1/0", "1/2x", "/2"})
    EXPECT_THROW(parse_shard(bad), ConfigError) << bad;
}

TEST(BatchInputs, HashFollowsTheBytesAndTheSettings) {
  const fs::path file = fs::path(testing::temp_dir("batch_hash")) / "m.stl";
  touch(file, "solid a");
  const std::string h = batch_input_hash(file.string(), "s1");
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(h, batch_input_hash(file.string(), "s1"));
  EXPECT_NE(h, batch_input_hash(file.string(), "s2"));
  touch(file, "solid b");
  EXPECT_NE(h, batch_input_hash(file.string(), "s1"));
  // FNV-1a 64 of the empty input is its offset basis.
  touch(file, "");
  EXPECT_EQ(batch_input_hash(file.string(), ""), "cbf29ce484222325");
}

TEST(HandFrames, RobotiqLinksCloseAlongTheirUrdfAxes) {
  const Gripper robotiq = load_gripper("robotiq_2f85");
  const Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  // ros2_robotiq_gripper: left knuckle at +x of robotiq_85_base_link; quadgrasp's left is -x.
  const Eigen::Isometry3d a = hand_pose(hand_frame("robotiq_85_base_link", robotiq), robotiq, tcp);
  EXPECT_TRUE(a.linear().col(0).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(a.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(a.translation().isApprox(Eigen::Vector3d(0, 0, -robotiq.tcp_offset), 1e-12));
  // ros-industrial robotiq_arg2f: left outer knuckle at -y of robotiq_arg2f_base_link.
  const Eigen::Isometry3d b =
      hand_pose(hand_frame("robotiq_arg2f_base_link", robotiq), robotiq, tcp);
  EXPECT_TRUE(b.linear().col(1).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(b.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_THROW(hand_frame("panda_hand", robotiq), ConfigError);
  EXPECT_THROW(hand_frame("no_such_link", robotiq), ConfigError);
}

}  // namespace
}  // namespace quadgrasp
