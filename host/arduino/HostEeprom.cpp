// The virtual board's EEPROM: kEepromSize bytes in memory, written through to a file when one is
// attached.
#include <EEPROM.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "HostArduino.h"

static_assert(E2END + 1 == hostarduino::kEepromSize, "host EEPROM size must match E2END");

namespace hostarduino {
namespace {
uint8_t memory[kEepromSize];
bool initialised = false;
int fileFd = -1;
uint32_t writes = 0;

void ensureInitialised() {
  if (initialised) return;
  memset(memory, 0xFF, sizeof(memory));
  initialised = true;
}
}  // namespace

bool openEepromFile(const std::string& path, std::string* error) {
  closeEepromFile(false);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (error) *error = "cannot open EEPROM file '" + path + "': " + strerror(errno);
    return false;
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    if (error) *error = "cannot stat EEPROM file '" + path + "': " + strerror(errno);
    ::close(fd);
    return false;
  }
  uint8_t contents[kEepromSize];
  memset(contents, 0xFF, sizeof(contents));
  if (st.st_size == 0) {
    // A new file: write the erased state so it always holds the whole EEPROM.
    if (pwrite(fd, contents, sizeof(contents), 0) != static_cast<ssize_t>(sizeof(contents))) {
      if (error) *error = "cannot write EEPROM file '" + path + "': " + strerror(errno);
      ::close(fd);
      return false;
    }
  } else if (st.st_size != static_cast<off_t>(kEepromSize)) {
    if (error) {
      *error = "EEPROM file '" + path + "' has " + std::to_string(st.st_size) + " bytes, expected " +
               std::to_string(kEepromSize) + " (not an EEPROM image of this board; it was left alone)";
    }
    ::close(fd);
    return false;
  } else if (pread(fd, contents, sizeof(contents), 0) != static_cast<ssize_t>(sizeof(contents))) {
    if (error) *error = "cannot read EEPROM file '" + path + "': " + strerror(errno);
    ::close(fd);
    return false;
  }
  memcpy(memory, contents, sizeof(memory));
  initialised = true;
  fileFd = fd;
  return true;
}

void closeEepromFile(bool erase) {
  if (fileFd >= 0) ::close(fileFd);
  fileFd = -1;
  if (erase) {
    initialised = false;
    ensureInitialised();
    writes = 0;
  }
}

uint32_t eepromWriteCount() { return writes; }

}  // namespace hostarduino

using namespace hostarduino;

extern "C" {

uint8_t eeprom_read_byte(const uint8_t* addr) {
  ensureInitialised();
  const uintptr_t i = reinterpret_cast<uintptr_t>(addr);
  return i < kEepromSize ? memory[i] : 0xFF;
}

void eeprom_write_byte(uint8_t* addr, uint8_t value) {
  ensureInitialised();
  const uintptr_t i = reinterpret_cast<uintptr_t>(addr);
  if (i >= kEepromSize) return;
  memory[i] = value;
  ++writes;
  if (fileFd >= 0) {
    // Best effort, like the chip: a failed write leaves the old byte in the file.
    if (pwrite(fileFd, &value, 1, static_cast<off_t>(i)) != 1) {
    }
  }
}

}  // extern "C"
