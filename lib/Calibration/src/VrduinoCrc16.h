// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final XOR):
// catches every error of up to 3 bits and every burst up to 16 bits in a short record.
// Check value: crc16("123456789") = 0x29B1.
#ifndef VRDUINO_CRC16_H
#define VRDUINO_CRC16_H

#include <stddef.h>
#include <stdint.h>

const uint16_t kCrc16Initial = 0xFFFF;

// Continues crc over n bytes (start with kCrc16Initial).
uint16_t crc16Update(uint16_t crc, const uint8_t* data, size_t n);

inline uint16_t crc16(const uint8_t* data, size_t n) { return crc16Update(kCrc16Initial, data, n); }

#endif
