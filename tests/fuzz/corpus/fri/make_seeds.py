#!/usr/bin/env python3
"""Writes the fuzz_fri seed corpus (layout: docs/fri-wire.md)."""
import struct

def frame(x, y, z):
    return [1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z]

def msr(seq, state, quality=3, period=0.01):
    b = bytearray(916)
    struct.pack_into('<HHHH', b, 0, seq, 0, 916, 0x2006)
    struct.pack_into('<fHHfff', b, 140, 0.0, state, quality, period, period, 0.0)
    struct.pack_into('<HH', b, 180, 0x7F, 2)
    struct.pack_into('<12f', b, 216 + 28, *frame(0.5, 0.0, 0.4))
    struct.pack_into('<12f', b, 216 + 132, *frame(0.5, 0.0, 0.4))
    struct.pack_into('<12f', b, 216 + 180, *frame(0.0, 0.0, 0.0))  # no FRI offset: identity
    return bytes(b)

def cmd():
    b = bytearray(376)
    struct.pack_into('<HHHH', b, 0, 1, 1, 376, 0x1005)
    struct.pack_into('<I', b, 140, 0x3500)
    struct.pack_into('<12f', b, 172, *frame(0.5, 0.0, 0.4))
    struct.pack_into('<6f', b, 328, 1000, 1000, 1000, 100, 100, 100)
    struct.pack_into('<6f', b, 352, *([0.7] * 6))
    return bytes(b)

def plausible(seq, state, dt_byte=20, skill_mode=0, skill_value=None):
    # dt, op=3, seq u16, state, quality, period flag, poke, then the skill's mode byte (+ f32)
    out = bytes([dt_byte, 3]) + struct.pack('<H', seq) + bytes([state, 3, 0, 0, skill_mode])
    if skill_value is not None:
        out += struct.pack('<f', skill_value)
    return out

open('valid_msr_mon.bin', 'wb').write(msr(1, 1))
open('valid_cmd.bin', 'wb').write(cmd())
seq = struct.pack('<H', 65530) + bytes([1])
for s in range(1, 4):
    seq += plausible(s, 1)
for s in range(4, 12):
    seq += plausible(s, 2, skill_mode=1 if s % 3 == 0 else 0, skill_value=0.001 if s % 3 == 0 else None)
seq += bytes([100, 2])  # timeout 50 ms later: watchdog
seq += plausible(12, 2, skill_mode=5, skill_value=float('nan'))
open('sequence_mon_cmd_loss.bin', 'wb').write(seq)
raw = struct.pack('<H', 0) + bytes([1]) + bytes([20, 0]) + struct.pack('<H', 916) + msr(7, 2)
open('sequence_raw_cmd.bin', 'wb').write(raw)
