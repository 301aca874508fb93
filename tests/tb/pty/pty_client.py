#!/usr/bin/python3
"""pty_client.py - a serial client of the served board written from the protocol's README
(hls/link/README.md), independent of the project's C++: opens the pty with pyserial, sends one
request frame and checks the response frame (SOF, echoed sequence number, LEN, CRC, reply code).

usage: pty_client.py DEVICE [--baud 921600]
Exit status 0 when the response is right, 1 otherwise (the reason on stderr)."""
import argparse
import sys

import serial  # Debian python3-serial (run with /usr/bin/python3)

SOF = 0xA5


def crc16_ccitt_false(data):
    crc = 0xFFFF
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
            crc &= 0xFFFF
    return crc


def frame(seq, payload):
    body = bytes([seq, len(payload)]) + bytes(payload)
    c = crc16_ccitt_false(body)
    return bytes([SOF]) + body + bytes([c >> 8, c & 0xFF])


def pack(fields, nbytes):
    """fields: (value, bits) pairs packed LSB first into a little-endian bit string."""
    v, pos = 0, 0
    for value, bits in fields:
        v |= (value & ((1 << bits) - 1)) << pos
        pos += bits
    return v.to_bytes(nbytes, "little")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("device")
    ap.add_argument("--baud", type=int, default=921600)
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds to wait for the answer")
    a = ap.parse_args()
    # A straight-ahead request: kappa 0.001, Fz 3500 N, mu 0.8, 20 m/s, Mz_ref 0, Tt 100 Nm
    # (raw patterns: kappa LSB 2^-16, Fz 2^-4 N, mu 2^-16, v 2^-10 m/s, Mz 2^-4 Nm, Tt 2^-8 Nm).
    fields = [(round(0.001 * 2**16), 15)] * 4 + [(3500 * 16, 17)] * 4 + [
        (round(0.8 * 2**16), 17), (20 * 1024, 16), (0, 18), (100 * 256, 20)]
    req = frame(0x3C, pack(fields, 25))
    with serial.Serial(a.device, a.baud, timeout=a.timeout) as port:
        port.write(req)
        resp = port.read(15)
    if len(resp) != 15:
        print(f"pty_client: {len(resp)} of 15 response bytes within {a.timeout} s", file=sys.stderr)
        return 1
    if resp[0] != SOF or resp[1] != 0x3C or resp[2] != 10:
        print(f"pty_client: bad header {resp[:3].hex()}", file=sys.stderr)
        return 1
    if crc16_ccitt_false(resp[1:13]) != (resp[13] << 8 | resp[14]):
        print("pty_client: bad CRC", file=sys.stderr)
        return 1
    status = resp[3]
    if (status >> 2) & 3 != 0 or status & 3 != 0:
        print(f"pty_client: status byte {status:#04x}, expected solved and ok", file=sys.stderr)
        return 1
    tc = int.from_bytes(resp[4:13], "little")
    torques = []
    for i in range(4):
        t = (tc >> (18 * i)) & 0x3FFFF
        torques.append((t - (1 << 18) if t & (1 << 17) else t) / 256.0)
    if abs(sum(torques) - 100.0) > 4 / 256.0 or any(abs(t) > 500 for t in torques):
        print(f"pty_client: torques {torques} do not sum to Tt = 100 Nm", file=sys.stderr)
        return 1
    print("pty_client: ok, torques", " ".join(f"{t:.4f}" for t in torques))
    return 0


if __name__ == "__main__":
    sys.exit(main())
