#include <gtest/gtest.h>

#include "engine/anim/keyframe_list.h"

namespace kf {
namespace {

// A one-RBT frame tagged by its x translation, so the tests can tell frames apart.
Frame tagged(double tag) { return Frame{RigTForm(Vec3(tag, 0, 0))}; }
double tag_of(const Keyframe* f) { return f ? (*f)[0].t.x : -999; }

std::vector<double> tags(const KeyframeList& list) {
  std::vector<double> out;
  for (const Frame& f : list.snapshot()) out.push_back(f[0].t.x);
  return out;
}

KeyframeList list_of(std::initializer_list<double> values) {
  KeyframeList list;
  for (double v : values) list.insert_after_current(tagged(v));
  return list;
}

TEST(KeyframeList, StartsEmptyWithNoCurrentFrame) {
  KeyframeList list;
  EXPECT_TRUE(list.empty());
  EXPECT_EQ(list.current(), nullptr);
  EXPECT_FALSE(list.current_index().has_value());
}

TEST(KeyframeList, NewInsertsAfterCurrentAndMakesItCurrent) {
  KeyframeList list = list_of({1, 2, 3});
  EXPECT_EQ(tags(list), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(list.current_index(), 2u);
  ASSERT_TRUE(list.retreat());
  list.insert_after_current(tagged(9));
  EXPECT_EQ(tags(list), (std::vector<double>{1, 2, 9, 3}));
  EXPECT_EQ(tag_of(list.current()), 9);
}

TEST(KeyframeList, UpdateOverwritesCurrent) {
  KeyframeList list = list_of({1, 2, 3});
  list.retreat();
  EXPECT_FALSE(list.update_current(tagged(7)));
  EXPECT_EQ(tags(list), (std::vector<double>{1, 7, 3}));
  EXPECT_EQ(list.current_index(), 1u);
}

TEST(KeyframeList, UpdateOnEmptyListActsAsNew) {
  KeyframeList list;
  EXPECT_TRUE(list.update_current(tagged(5)));
  EXPECT_EQ(tags(list), (std::vector<double>{5}));
  EXPECT_EQ(tag_of(list.current()), 5);
}

TEST(KeyframeList, AdvanceAtLastAndRetreatAtFirstChangeNothing) {
  KeyframeList list = list_of({1, 2});
  EXPECT_FALSE(list.advance());
  EXPECT_EQ(list.current_index(), 1u);
  EXPECT_TRUE(list.retreat());
  EXPECT_FALSE(list.retreat());
  EXPECT_EQ(list.current_index(), 0u);
  EXPECT_TRUE(list.advance());
  EXPECT_EQ(list.current_index(), 1u);
  KeyframeList empty;
  EXPECT_FALSE(empty.advance());
  EXPECT_FALSE(empty.retreat());
}

TEST(KeyframeList, DeleteMiddleMakesThePreviousCurrent) {
  KeyframeList list = list_of({1, 2, 3});
  list.retreat();
  EXPECT_TRUE(list.delete_current());
  EXPECT_EQ(tags(list), (std::vector<double>{1, 3}));
  EXPECT_EQ(tag_of(list.current()), 1);
}

TEST(KeyframeList, DeleteLastMakesThePreviousCurrent) {
  KeyframeList list = list_of({1, 2, 3});
  EXPECT_TRUE(list.delete_current());
  EXPECT_EQ(tags(list), (std::vector<double>{1, 2}));
  EXPECT_EQ(tag_of(list.current()), 2);
}

TEST(KeyframeList, DeleteFirstMakesTheNextCurrent) {
  KeyframeList list = list_of({1, 2, 3});
  list.retreat();
  list.retreat();
  EXPECT_TRUE(list.delete_current());
  EXPECT_EQ(tags(list), (std::vector<double>{2, 3}));
  EXPECT_EQ(tag_of(list.current()), 2);
  EXPECT_EQ(list.current_index(), 0u);
}

TEST(KeyframeList, DeleteOnlyFrameLeavesItUndefined) {
  KeyframeList list = list_of({1});
  EXPECT_TRUE(list.delete_current());
  EXPECT_TRUE(list.empty());
  EXPECT_EQ(list.current(), nullptr);
  EXPECT_FALSE(list.delete_current());
}

TEST(KeyframeList, ReplaceAllMakesTheFirstCurrent) {
  KeyframeList list = list_of({1, 2});
  list.replace_all({tagged(4), tagged(5), tagged(6)});
  EXPECT_EQ(tags(list), (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(tag_of(list.current()), 4);
  list.replace_all({});
  EXPECT_TRUE(list.empty());
  EXPECT_EQ(list.current(), nullptr);
}

TEST(KeyframeList, RevisionChangesWithTheFramesNotWithTheCursor) {
  KeyframeList list = list_of({1, 2, 3});
  auto r = list.revision();
  list.retreat();
  list.advance();
  list.set_current_index(0);
  EXPECT_EQ(list.revision(), r);
  for (auto change :
       {+[](KeyframeList& l) { l.update_current(tagged(9)); },
        +[](KeyframeList& l) { l.insert_after_current(tagged(8)); }, +[](KeyframeList& l) { l.delete_current(); },
        +[](KeyframeList& l) { l.replace_all({tagged(1)}); }}) {
    change(list);
    EXPECT_NE(list.revision(), r);
    r = list.revision();
  }
}

TEST(KeyframeList, SetCurrentIndex) {
  KeyframeList list = list_of({1, 2, 3});
  EXPECT_TRUE(list.set_current_index(0));
  EXPECT_EQ(tag_of(list.current()), 1);
  EXPECT_FALSE(list.set_current_index(3));
  EXPECT_EQ(tag_of(list.current()), 1);
}

// A splice replaces `removed` keyframes from `index` on with others, each with its timing, and gives back what it
// removed in order: fewer put in than taken out, more, and as many.
TEST(KeyframeList, SpliceReplacesARunAndGivesBackWhatItRemoved) {
  const auto steps = [](const std::vector<KeyTiming>& t) {
    std::vector<int> out;
    for (const KeyTiming& k : t) out.push_back(k.steps.value_or(0));
    return out;
  };
  const auto tagged_list = [](std::vector<Keyframe> in) {
    std::vector<double> out;
    for (const Keyframe& f : in) out.push_back(f[0].t.x);
    return out;
  };
  for (const std::size_t put : {0u, 1u, 2u, 3u}) {
    KeyframeList list = list_of({1, 2, 3, 4, 5});
    for (std::size_t i = 0; i < 5; ++i) list.set_timing(i, KeyTiming{static_cast<int>(i + 1)});
    std::vector<Keyframe> in;
    std::vector<KeyTiming> timing;
    std::vector<double> want{1};
    std::vector<int> want_steps{1};
    for (std::size_t i = 0; i < put; ++i) {
      in.push_back(tagged(10.0 + static_cast<double>(i)));
      timing.push_back(KeyTiming{static_cast<int>(10 + i)});
      want.push_back(10.0 + static_cast<double>(i));
      want_steps.push_back(static_cast<int>(10 + i));
    }
    want.insert(want.end(), {4, 5});
    want_steps.insert(want_steps.end(), {4, 5});
    const auto [frames, timings] = list.splice(1, 2, in, timing);
    EXPECT_EQ(tags(list), want) << put;
    EXPECT_EQ(steps(list.timing()), want_steps) << put;
    EXPECT_EQ(tagged_list(frames), (std::vector<double>{2, 3})) << put;
    EXPECT_EQ(steps(timings), (std::vector<int>{2, 3})) << put;
  }
  KeyframeList list = list_of({1, 2});
  EXPECT_THROW(list.splice(1, 2, {}, {}), std::logic_error);
}

}  // namespace
}  // namespace kf
