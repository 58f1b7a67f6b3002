// The instructor's JSON-line protocol (net/instructor_protocol.h): any byte
// stream framed into lines and parsed as the instructor server does, each
// line answered; every answer must be one line of valid JSON that echoes
// the request's id.
#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "net/instructor_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::net;
  return pheagle::fuzz::expect_only_input_errors([&] {
    LineFramer framer(512);
    framer.feed(pheagle::fuzz::text_of(data, size), [](LineFramer::Event e, std::string_view line) {
      if (e != LineFramer::Event::line) return;
      const InstructorParse p = parse_instructor_line(line);
      pheagle::fuzz::require(p.request.has_value() == p.error.empty(), "a line is a request or has an error, not both");
      const std::string reply = p.request ? ok_reply(p.id) : error_reply(p.id, p.error);
      pheagle::fuzz::require(!reply.empty() && reply.find('\n') == reply.size() - 1, "a reply is one line");
      const nlohmann::json j = nlohmann::json::parse(reply, nullptr, false);
      pheagle::fuzz::require(!j.is_discarded(), "a reply is valid JSON");
      if (p.id) pheagle::fuzz::require(j.contains("id") && j["id"] == *p.id, "a reply echoes the id");
    });
  });
}
