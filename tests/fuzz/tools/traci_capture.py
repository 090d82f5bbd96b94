#!/usr/bin/env python3
"""Records real SUMO TraCI replies as seeds of the traci_reply fuzz target.

Use it as the `sumo` the bridge launches: it starts the real sumo on the next port up
and relays the bridge's TraCI connection to it, saving every reply the bridge parses
as [kind][header][message] (the input format of traci_reply_fuzz.cpp):

  COOPSIM_TRACI_CAPTURE=DIR build/release/bin/coopsim bridge SCENARIO \
      --sumo-transport socket --sumo tests/fuzz/tools/traci_capture.py --steps 30

Then pick a few files of each kind into tests/fuzz/corpus/traci_reply/.
"""
import os
import socket
import struct
import subprocess
import sys
import time


def read_exact(sock, n):
    buf = b""
    while len(buf) < n:
        chunk = sock.recv(n - len(buf))
        if not chunk:
            return None
        buf += chunk
    return buf


def read_message(sock):
    head = read_exact(sock, 4)
    if head is None:
        return None
    (total,) = struct.unpack(">I", head)
    body = read_exact(sock, total - 4)
    return None if body is None else head + body


def command_ids(body):
    """The (id, first payload byte) of every command in a request body."""
    out, i = [], 0
    while i < len(body):
        n, header = body[i], 1
        if n == 0:
            (n,) = struct.unpack(">i", body[i + 1:i + 5])
            header = 5
        out.append((body[i + header], body[i + header + 1] if n > header + 1 else None))
        i += n
    return out


def kind_of(cmds):
    """traci_reply_fuzz.cpp's [kind][header] prefix for the reply to these commands."""
    ids = [c for c, _ in cmds]
    if ids == [0x00]:
        return bytes([1])
    if ids == [0x02]:
        return bytes([0])
    if 0xD4 in ids:
        return bytes([2, (ids.count(0xD4) - 1) | (0x80 if 0xA4 in ids else 0)])
    if ids == [0xAB] and cmds[0][1] == 0x23:
        return bytes([3])
    if ids == [0xDB]:
        return bytes([5])
    if len(ids) == 1 and ids[0] in (0x03, 0xC4, 0x7F):
        return bytes([4, ids[0]])
    return None


def main():
    args = sys.argv[1:]
    out_dir = os.environ["COOPSIM_TRACI_CAPTURE"]
    os.makedirs(out_dir, exist_ok=True)
    port = int(args[args.index("--remote-port") + 1])
    args[args.index("--remote-port") + 1] = str(port + 1)
    sumo = subprocess.Popen(["sumo"] + args)
    listener = socket.socket()
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    listener.bind(("127.0.0.1", port))
    listener.listen(1)
    client, _ = listener.accept()
    for _ in range(100):
        try:
            server = socket.create_connection(("127.0.0.1", port + 1))
            break
        except OSError:
            time.sleep(0.1)
    count = 0
    while True:
        request = read_message(client)
        if request is None:
            break
        server.sendall(request)
        reply = read_message(server)
        if reply is None:
            break
        client.sendall(reply)
        prefix = kind_of(command_ids(request[4:]))
        if prefix is not None:
            with open(os.path.join(out_dir, "k%d_%05d" % (prefix[0], count)), "wb") as f:
                f.write(prefix + reply[4:])
            count += 1
    client.close()
    server.close()
    sys.exit(sumo.wait())


if __name__ == "__main__":
    main()
