// bench_udp: round trips of Cassie's packets over loopback, median and p99.
//   1. echo: a 60-byte cassie_user_in_t datagram answered by a 699-byte cassie_out_t datagram
//      from a thread that only echoes (the socket and codec cost alone)
//   2. robot: the same against UdpRobotSim in lockstep (one 0.5 ms physics step per packet)
//
//   bench_udp [--packets N]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>
#include <vector>

#include "cassie_irl/common/cli.h"
#include "cassie_irl/hw/udp_robot_sim.h"

using namespace cassie_irl;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double median_us = 0, p99_us = 0, max_us = 0;
  int lost = 0;
};

Stats summarise(std::vector<double> us, int lost) {
  Stats s;
  s.lost = lost;
  if (us.empty()) return s;
  std::sort(us.begin(), us.end());
  s.median_us = us[us.size() / 2];
  s.p99_us = us[std::min(us.size() - 1, us.size() * 99 / 100)];
  s.max_us = us.back();
  return s;
}

// sends N user packets to `to`, each waiting for the state packet back
Stats roundTrips(hw::UdpSocket& client, const hw::Endpoint& to, int n) {
  std::vector<double> us;
  us.reserve(n);
  int lost = 0;
  hw::CassieUserIn in;
  hw::CassieUserInDatagram dg{};
  std::array<std::uint8_t, 2048> rx{};
  hw::PacketHeader header;
  hw::CassieOut out;
  for (int i = 0; i < n; ++i) {
    writeDatagram(hw::PacketHeader{static_cast<std::uint8_t>(i), 0}, in, dg);
    const auto t0 = Clock::now();
    client.sendTo(dg.data(), dg.size(), to);
    const hw::RecvResult r = client.receive(rx.data(), rx.size(), 100);
    const auto t1 = Clock::now();
    if (r.status != hw::RecvStatus::kOk || !readDatagram(rx.data(), r.size, header, out)) {
      ++lost;
      continue;
    }
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  return summarise(std::move(us), lost);
}

void print(const char* name, const Stats& s) {
  std::cout << name << ": median " << s.median_us << " us, p99 " << s.p99_us << " us, max " << s.max_us << " us, lost "
            << s.lost << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Round trips of Cassie's UDP packets over loopback (median, p99): a bare echo and the simulated robot"};
  int packets = 5000;
  app.add_option("--packets", packets, "round trips per measurement")->capture_default_str();
  if (auto code = parseCommandLine(app, argc, argv, "bench_udp")) return *code;

  {
    hw::UdpSocket server("127.0.0.1", 0), client("127.0.0.1", 0);
    std::atomic<bool> stop{false};
    std::thread echo([&] {
      std::array<std::uint8_t, 2048> rx{};
      hw::CassieOut out;
      hw::CassieOutDatagram dg{};
      std::uint8_t seq = 0;
      while (!stop.load()) {
        const hw::RecvResult r = server.receive(rx.data(), rx.size(), 20);
        if (r.status != hw::RecvStatus::kOk || r.size != hw::kCassieUserInDatagramBytes) continue;
        writeDatagram(hw::PacketHeader{++seq, rx[0]}, out, dg);
        server.sendToLastSender(dg.data(), dg.size());
      }
    });
    print("echo  (699 B answer)", roundTrips(client, server.localEndpoint(), packets));
    stop = true;
    echo.join();
  }
  {
    hw::UdpRobotSimConfig config;
    config.port = 0;
    hw::UdpRobotSim robot(config);
    hw::UdpSocket client("127.0.0.1", 0);
    std::atomic<bool> stop{false};
    std::thread loop([&] { robot.run(stop); });
    const hw::Endpoint to = hw::Endpoint::resolve("127.0.0.1", robot.port());
    print("robot (lockstep step)", roundTrips(client, to, packets));
    stop = true;
    loop.join();
  }
  return 0;
}
