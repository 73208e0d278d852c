"""Free ports for one run: its ROS master port and its V2X UDP block.

One mechanism for every caller: the runner (coopdrive_tools.procs.RosSession, hence sweeps)
and the rostests import it; the command line (python -m coopdrive_tools.ports) is the same. Two runs on one machine (two sweeps, two
`make test`, a test next to a sweep) never get the same ports.

  ports ros                                          a free TCP port for the ROS master
  ports v2x <n_avs> <v2x.yaml> <owner pid> [seed]
                                                     a V2X_PORT_OFFSET whose block is free,
                                                     reserved for <owner pid>
  ports release <owner pid>                          drop that pid's reservations

The V2X block of a run (src/nodes/v2x_ports.hpp) is port_base + offset + 0 (v2x_channel),
+ 1 (RSU), + 2 + i (AV i), i < n_avs. Both kinds of port lie above the kernel's ephemeral
range (ip_local_port_range, 32768-60999 here): a port inside it can be handed to another
process's outgoing socket between this check and the node's bind (seen once with 20 AVs).
A block free now can still be taken by a run started at the same moment before either
binds (seen in a sweep: two runs, one RSU port), so each run reserves its block with a file
/tmp/coopdrive_ports/<first port> naming its owner's pid, created exclusively; a
reservation whose pid is gone is stale and reclaimed.
"""
import os
import random
import socket
import sys

LOCK_DIR = '/tmp/coopdrive_ports'
SLOT = 32  # V2X blocks start on multiples of this above the lowest offset: up to 30 AVs a run


def _ephemeral_high():
    try:
        return int(open('/proc/sys/net/ipv4/ip_local_port_range').read().split()[1])
    except (OSError, ValueError, IndexError):
        return 60999


def _bindable(ports, kind):
    socks = []
    try:
        for p in ports:
            s = socket.socket(socket.AF_INET, kind)
            socks.append(s)
            s.bind(('127.0.0.1', p))
        return True
    except OSError:
        return False
    finally:
        for s in socks:
            s.close()


def ros_port(rng=None):
    """A TCP port free now, above the ephemeral range (for `roscore -p` / `roslaunch -p`)."""
    rng = rng or random.Random()
    hi = _ephemeral_high()
    lo = hi + 1 if hi < 65000 else 20000
    for port in rng.sample(range(lo, 65536), min(400, 65536 - lo)):
        if _bindable([port], socket.SOCK_STREAM):
            return port
    raise RuntimeError('free_ports: no free TCP port above %d' % lo)


def _reserve(first, owner):
    path = os.path.join(LOCK_DIR, str(first))
    for _ in range(2):
        try:
            fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            os.write(fd, str(owner).encode())
            os.close(fd)
            return True
        except FileExistsError:
            try:
                with open(path) as f:
                    pid = int(f.read().strip() or 0)
                os.kill(pid, 0)
                return False  # a live run holds it
            except (ValueError, ProcessLookupError, FileNotFoundError):
                try:
                    os.unlink(path)  # stale: its run is gone
                except FileNotFoundError:
                    pass
            except PermissionError:
                return False
    return False


def port_base(v2x_yaml):
    import yaml
    with open(v2x_yaml) as f:
        return int(yaml.safe_load(f)['port_base'])


def block(v2x_yaml, offset, n_avs):
    """The UDP ports of a run's V2X block (src/nodes/v2x_ports.hpp, the C++ side of the same
    rule): {'channel': port_base + offset, 'rsu': + 1, 'avs': [+ 2 + i for AV i < n_avs]}."""
    first = port_base(v2x_yaml) + int(offset)
    return {'channel': first, 'rsu': first + 1, 'avs': [first + 2 + i for i in range(int(n_avs))]}


def v2x_offset(n_avs, v2x_yaml, owner=None, seed=None):
    """A V2X port offset whose whole block (2 + n_avs UDP ports) is free, reserved for
    `owner` (a pid, default this process) until release(owner) or that process's end."""
    base = port_base(v2x_yaml)
    block = 2 + int(n_avs)
    owner = os.getpid() if owner is None else int(owner)
    rng = random.Random(seed)  # runs started together try different blocks
    lo = max(0, _ephemeral_high() + 1 - base)
    slots = (65535 - block - base - lo) // SLOT
    if slots <= 0:
        lo, slots = 0, (65535 - block - base) // SLOT
    os.makedirs(LOCK_DIR, exist_ok=True)
    for _ in range(200):
        offset = lo + rng.randrange(0, slots) * SLOT
        first = base + offset
        if _bindable(range(first, first + block), socket.SOCK_DGRAM) and _reserve(first, owner):
            return offset
    raise RuntimeError('free_ports: no free block of %d UDP ports above %d' % (block, base))


_ATEXIT = []


def run_ports(n_avs=1, v2x_yaml=None):
    """(ROS port, V2X port offset) for one run started by this process (the rostests):
    the block reserved until this process ends."""
    if v2x_yaml is None:
        from coopdrive_tools import path
        v2x_yaml = path('config', 'v2x.yaml')
    if not _ATEXIT:
        import atexit
        atexit.register(release)
        _ATEXIT.append(True)
    return ros_port(), v2x_offset(n_avs, v2x_yaml)


def release(owner=None):
    """Removes the reservations of `owner` (default this process)."""
    owner = str(os.getpid() if owner is None else int(owner))
    try:
        names = os.listdir(LOCK_DIR)
    except FileNotFoundError:
        return
    for name in names:
        path = os.path.join(LOCK_DIR, name)
        try:
            with open(path) as f:
                mine = f.read().strip() == owner
            if mine:
                os.unlink(path)
        except OSError:
            pass


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    usage = 'usage:\n' + __doc__.split('\n\n')[2]
    if len(argv) >= 1 and argv[0] in ('-h', '--help'):
        print(__doc__)
        return 0
    try:
        if argv[:1] == ['ros'] and len(argv) == 1:
            print(ros_port())
        elif argv[:1] == ['v2x'] and len(argv) in (4, 5):
            seed = int(argv[4]) if len(argv) == 5 else None
            print(v2x_offset(int(argv[1]), argv[2], int(argv[3]), seed))
        elif argv[:1] == ['release'] and len(argv) == 2:
            release(int(argv[1]))
        else:
            sys.stderr.write(usage + '\n')
            return 2
    except (RuntimeError, OSError, ValueError, KeyError) as e:
        sys.stderr.write('%s\n' % e)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
