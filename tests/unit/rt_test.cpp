// shared/rt: the deadline arithmetic of the absolute-time sleeper and its overrun accounting (no timed
// assertions), and the real-time set-up asked for nothing or refused (as in CI without privileges).
#include <gtest/gtest.h>
#include <linux/capability.h>
#include <pthread.h>
#include <sched.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <thread>

#include "rt/periodic_wakeup.hpp"
#include "rt/rt_setup.hpp"

namespace ildvs::rt {
namespace {

TEST(AbsoluteSleep, DeadlinesBecomeSecondsAndNanoseconds) {
  constexpr timespec t = to_timespec(12'345'678'901);
  EXPECT_EQ(t.tv_sec, 12);
  EXPECT_EQ(t.tv_nsec, 345'678'901);
  EXPECT_EQ(to_timespec(999'999'999).tv_sec, 0);
  EXPECT_EQ(to_timespec(999'999'999).tv_nsec, 999'999'999);
  EXPECT_EQ(to_timespec(1'000'000'000).tv_sec, 1);
  EXPECT_EQ(to_timespec(1'000'000'000).tv_nsec, 0);
}

TEST(AbsoluteSleep, ADeadlineInThePastReturnsAtOnce) {
  // No duration is asserted: only that a past deadline is reached, not slept through for a period.
  EXPECT_EQ(sleep_until_or_signal(clock::monotonic_ns() - 1'000'000'000), Woke::at_deadline);
  sleep_until(0);
}

TEST(PeriodicWakeup, DeadlinesAdvanceByWholePeriodsFromTheStart) {
  PeriodicWakeup w(2'500'000, 7'000'000);
  EXPECT_EQ(w.next_deadline_ns(), 7'000'000);
  for (int k = 0; k < 4; ++k) {
    const Tick t = w.account(7'000'000 + k * 2'500'000 + 100);  // always 100 ns late: never an overrun
    EXPECT_EQ(t.scheduled_ns, 7'000'000 + k * 2'500'000);
    EXPECT_EQ(t.late_ns, 100);
    EXPECT_FALSE(t.overrun);
  }
  EXPECT_EQ(w.next_deadline_ns(), 17'000'000);
  EXPECT_EQ(w.overruns(), 0u);
}

TEST(PeriodicWakeup, LateWakeUpsAreOverrunsAndMissedDeadlinesAreSkipped) {
  PeriodicWakeup w(1'000'000, 10'000'000);
  Tick t = w.account(10'000'050);  // 50 ns late
  EXPECT_FALSE(t.overrun);
  EXPECT_EQ(t.late_ns, 50);
  t = w.account(11'000'000);
  EXPECT_FALSE(t.overrun);
  t = w.account(15'500'000);  // meant for 12 ms: 3.5 periods late
  EXPECT_TRUE(t.overrun);
  EXPECT_EQ(t.late_ns, 3'500'000);
  EXPECT_EQ(w.skipped_periods(), 3u);
  EXPECT_EQ(w.streak(), 1u);
  t = w.account(16'000'100);  // the next deadline is 16 ms, not 13 ms
  EXPECT_EQ(t.scheduled_ns, 16'000'000);
  EXPECT_FALSE(t.overrun);
  EXPECT_EQ(w.streak(), 0u);
  EXPECT_EQ(w.overruns(), 1u);
}

TEST(PeriodicWakeup, ExactlyOnePeriodLateIsNotAnOverrun) {
  PeriodicWakeup w(1'000'000, 0);
  EXPECT_FALSE(w.account(1'000'000).overrun);
  EXPECT_EQ(w.next_deadline_ns(), 1'000'000);
  EXPECT_TRUE(w.account(2'000'001).overrun);
  EXPECT_EQ(w.skipped_periods(), 1u);
  EXPECT_EQ(w.next_deadline_ns(), 3'000'000);
}

TEST(RtSetup, PriorityZeroStaysSchedOtherAndSaysSo) {
  Report r;
  configure_thread({.priority = 0, .cpu = -1, .prefault_stack_bytes = 64 * 1024}, r);
  EXPECT_FALSE(r.fifo);
  EXPECT_FALSE(r.pinned);
  EXPECT_EQ(r.text, "SCHED_OTHER (priority 0), timing is not real-time");
  int policy = -1;
  sched_param p{};
  ASSERT_EQ(pthread_getschedparam(pthread_self(), &policy, &p), 0);
  EXPECT_EQ(policy, SCHED_OTHER);
}

TEST(RtSetup, MemoryNotAskedForIsNotLocked) {
  Report r;
  lock_memory(false, r);
  EXPECT_FALSE(r.memory_locked);
  EXPECT_EQ(r.text, "memory not locked (lock_memory: false)");
}

// Without CAP_SYS_NICE (dropped here in a child process, so a root run tests the same path as CI): SCHED_FIFO
// is refused, reported, and the thread carries on with SCHED_OTHER.
TEST(RtSetup, WithoutThePrivilegeFifoIsRefusedAndReported) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct caps[2]{};
    if (syscall(SYS_capget, &header, caps) != 0) _exit(10);
    caps[0].effective &= ~(1u << CAP_SYS_NICE);
    if (syscall(SYS_capset, &header, caps) != 0) _exit(11);
    Report r;
    configure_thread({.priority = 10, .cpu = -1, .prefault_stack_bytes = 0}, r);
    int policy = -1;
    sched_param p{};
    pthread_getschedparam(pthread_self(), &policy, &p);
    if (r.fifo || policy != SCHED_OTHER) _exit(12);
    if (r.text !=
        "SCHED_FIFO not permitted (Operation not permitted): running with SCHED_OTHER, timing is not "
        "real-time")
      _exit(13);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0)
      << "10/11: capabilities not dropped, 12: FIFO granted, 13: another report";
}

TEST(RtSetup, AnOutOfRangePriorityIsRefusedAndReported) {
  Report r;
  std::thread t([&] { configure_thread({.priority = 100, .cpu = -1, .prefault_stack_bytes = 0}, r); });
  t.join();
  EXPECT_FALSE(r.fifo);
  EXPECT_EQ(r.text,
            "SCHED_FIFO not permitted (Invalid argument): running with SCHED_OTHER, timing is not real-time");
}

TEST(RtSetup, AMissingCpuIsReportedNotPinned) {
  Report r;
  std::thread t(
      [&] { configure_thread({.priority = 0, .cpu = CPU_SETSIZE - 1, .prefault_stack_bytes = 0}, r); });
  t.join();
  EXPECT_FALSE(r.pinned);
  EXPECT_TRUE(r.text.starts_with("could not pin to CPU " + std::to_string(CPU_SETSIZE - 1) + " (")) << r.text;
}

}  // namespace
}  // namespace ildvs::rt
