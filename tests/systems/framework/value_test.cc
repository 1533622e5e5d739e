#include "systems/framework/value.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "systems/framework/atomic_file.h"
#include "systems/framework/state.h"

namespace marlo::systems {
namespace {

using ::testing::HasSubstr;

struct Message {
  int a = 0;
  std::string b;
};

TEST(ValueTest, HoldsAndClonesAnyCopyableType) {
  auto value = AbstractValue::Make(Message{3, "x"});
  auto copy = value->Clone();
  value->get_mutable_value<Message>().a = 4;
  EXPECT_EQ(value->get_value<Message>().a, 4);
  EXPECT_EQ(copy->get_value<Message>().a, 3);
  copy->SetFrom(*value);
  EXPECT_EQ(copy->get_value<Message>().a, 4);
}

TEST(ValueTest, WrongTypeNamesBothTypes) {
  auto value = AbstractValue::Make(Message{});
  try {
    value->get_value<double>();
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("marlo::systems::(anonymous namespace)::Message"));
    EXPECT_THAT(e.what(), HasSubstr("double"));
  }
  EXPECT_EQ(PrettyTypeName(typeid(Eigen::VectorXd)), "Eigen::VectorXd");
}

TEST(StateTest, CopyIsDeepAndCopyFromReusesStorage) {
  DiscreteValues values({Eigen::VectorXd::Ones(2)});
  EXPECT_EQ(values.num_groups(), 1);
  EXPECT_THROW(values.get_vector(1), std::out_of_range);
  DiscreteValues other({Eigen::VectorXd::Zero(2)});
  other.CopyFrom(values);
  EXPECT_EQ(other.get_vector(0), Eigen::VectorXd::Ones(2));
}

TEST(AtomicFileTest, WritesAndReadsBack) {
  const auto path = std::filesystem::temp_directory_path() / "marlo_atomic_test" / "a.txt";
  WriteFileAtomically(path, "hello\n");
  EXPECT_EQ(ReadFile(path), "hello\n");
  WriteFileAtomically(path, "again\n");
  EXPECT_EQ(ReadFile(path), "again\n");
  EXPECT_THAT([&] { WriteFileAtomically(path / "under_a_file.txt", "x"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("cannot create its folder")));
  EXPECT_THAT([] { ReadFile("/nonexistent/file.txt"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("/nonexistent/file.txt")));
  std::filesystem::remove_all(path.parent_path());
}

}  // namespace
}  // namespace marlo::systems
