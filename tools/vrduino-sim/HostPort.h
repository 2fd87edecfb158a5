// The virtual board's USB serial port on the host side: stdin/stdout or a pseudo-terminal.
#ifndef VRDUINO_SIM_TOOL_HOST_PORT_H
#define VRDUINO_SIM_TOOL_HOST_PORT_H

#include <stdint.h>

#include <memory>
#include <string>

class HostPort {
 public:
  virtual ~HostPort() = default;
  // Appends the bytes waiting from the host program to in, waiting at most timeoutUs (0 = do not
  // wait) for the first one.
  virtual void receive(std::string& in, int64_t timeoutUs) = 0;
  // Whether a program has the port open (what `if (Serial)` reports).
  virtual bool connected() = 0;
  // True while a program that has just opened the port sets it up: board time stands still until
  // then (Simulation::pump), so the sketch's wait for the port, counted in board time, does not run
  // out at --speed or --fast before the port counts as connected.
  virtual bool settling() { return false; }
  // Sends the board's bytes; they are discarded while no program has the port open. Returns false
  // when the port is gone for good (stdout closed): the simulator then stops.
  virtual bool send(const std::string& bytes) = 0;
  // Bytes discarded so far (no reader, or a reader that stopped reading).
  virtual uint64_t droppedBytes() const = 0;
};

std::unique_ptr<HostPort> makeStdioPort();
// Creates the pseudo-terminal and the link at linkPath (an existing link there is replaced, any
// other file is refused). nullptr with a message on failure. The link is removed by the destructor.
std::unique_ptr<HostPort> makePtyPort(const std::string& linkPath, std::string& error);

#endif
