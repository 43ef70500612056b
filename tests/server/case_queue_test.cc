#include "server/case_queue.h"

#include <gtest/gtest.h>

#include <thread>

namespace dynderiv::server {
namespace {

TEST(CaseQueueTest, HighestPriorityFirstThenFirstComeFirstServed) {
  CaseQueue q(10);
  q.Push(1, 0);
  q.Push(2, 5);
  q.Push(3, 0);
  q.Push(4, 5);
  q.Push(5, -3);
  std::vector<int64_t> order;
  for (int n = 0; n < 5; ++n) order.push_back(*q.Pop());
  EXPECT_EQ(order, (std::vector<int64_t>{2, 4, 1, 3, 5}));
}

TEST(CaseQueueTest, BoundRemoveAndClose) {
  CaseQueue q(2);
  EXPECT_TRUE(q.HasRoom());
  q.Push(1, 0);
  q.Push(2, 0);
  EXPECT_FALSE(q.HasRoom());
  EXPECT_TRUE(q.Remove(1));
  EXPECT_FALSE(q.Remove(1));
  EXPECT_TRUE(q.HasRoom());
  EXPECT_EQ(*q.Pop(), 2);
  std::optional<int64_t> got = 42;
  std::thread waiter([&] { got = q.Pop(); });
  q.Close();
  waiter.join();
  EXPECT_FALSE(got.has_value());
}

}  // namespace
}  // namespace dynderiv::server
