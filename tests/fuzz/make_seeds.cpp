// Writes the seed datagrams of the binary-format harnesses into
// tests/fuzz/corpus/<harness>/ (run once after a format changes:
// build-asan/tests/fuzz/fuzz_make_seeds tests/fuzz/corpus). Each seed is a
// datagram the encoder writes from a plausible state, so the fuzzer starts
// from bytes that decode; node and FGNetFDM seeds carry the harness's
// selector byte first.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "cab/node_datagram.h"
#include "net/dis_entity_state.h"
#include "net/fg_net_ctrls.h"
#include "net/fg_net_fdm.h"
#include "net/visual_datagram.h"

namespace {
namespace fs = std::filesystem;

void write(const fs::path& dir, const std::string& name, const void* data, std::size_t n, int selector = -1) {
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  if (selector >= 0) out.put(static_cast<char>(selector));
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
}
}  // namespace

int main(int argc, char** argv) {
  using namespace pheagle;
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  {
    cab::NodeDatagram in;
    in.kind = cab::DatagramKind::inputs;
    in.count = 16;
    in.sequence = 7;
    in.echo = 6;
    for (int i = 0; i < 16; ++i) in.values[static_cast<std::size_t>(i)] = -5.0 + 0.6 * i;
    std::array<std::uint8_t, cab::node_max_bytes> b{};
    write(root / "node_datagram", "inputs16.bin", b.data(), cab::encode(in, b), 16);
    cab::NodeDatagram out = in;
    out.kind = cab::DatagramKind::outputs;
    out.count = 32;
    write(root / "node_datagram", "outputs32.bin", b.data(), cab::encode(out, b), 0x80 | 32);
    cab::NodeDatagram hb;
    hb.heartbeat = true;
    hb.sequence = 1;
    write(root / "node_datagram", "heartbeat.bin", b.data(), cab::encode(hb, b), 16);
  }
  std::vector<std::byte> buf(4096);
  {
    net::FgNetFdm f;
    f.longitude_rad = -2.1;
    f.latitude_rad = 0.61;
    f.altitude_m = 1524;
    f.theta_rad = 0.05f;
    f.vcas_kt = 120;
    f.num_engines = 1;
    f.rpm[0] = 2400;
    f.num_tanks = 2;
    f.num_wheels = 3;
    f.wow = {1, 1, 1};
    write(root / "fg_net_fdm", "v24.bin", buf.data(), net::encode_fg_net_fdm(f, net::FgNetFdmVersion::v24, buf), 0);
    write(root / "fg_net_fdm", "v25.bin", buf.data(), net::encode_fg_net_fdm(f, net::FgNetFdmVersion::v25, buf), 1);
  }
  {
    net::FgNetCtrls c;
    c.elevator_norm = -0.2;
    c.num_engines = 1;
    c.gear_handle = 1;
    write(root / "fg_net_ctrls", "ctrls.bin", buf.data(), net::encode_fg_net_ctrls(c, buf));
  }
  {
    net::EntityStatePdu p;
    p.location_ecef_m = {-2.7e6, -4.3e6, 3.8e6};
    p.marking = net::dis_marking("PHEAGLE");
    write(root / "dis_entity_state", "v7.bin", buf.data(), net::encode_entity_state(p, buf));
    p.protocol_version = 6;
    write(root / "dis_entity_state", "v6.bin", buf.data(), net::encode_entity_state(p, buf));
  }
  {
    net::VisualDatagram v;
    v.sequence = 42;
    v.state.alt_ft = 5000;
    v.state.vt_fps = 176;
    write(root / "visual_datagram", "cruise.bin", buf.data(), net::encode_visual(v, buf));
  }
  return 0;
}
