"""coopdrive_tools.ports: the run's V2X block (the C++ rule of src/nodes/v2x_ports.hpp) and
its reservation."""
import os
import subprocess

from coopdrive_tools import ports


def v2x_yaml(tmp_path, base):
    f = tmp_path / 'v2x.yaml'
    f.write_text('port_base: %d   # [-] first UDP port\n' % base)
    return str(f)


def test_the_block_is_channel_rsu_then_one_port_per_av(tmp_path):
    b = ports.block(v2x_yaml(tmp_path, 47000), 64, 3)
    assert b == {'channel': 47064, 'rsu': 47065, 'avs': [47066, 47067, 47068]}


def test_an_offset_is_reserved_for_its_owner_and_released(tmp_path):
    y = v2x_yaml(tmp_path, 20000)
    owner = subprocess.Popen(['sleep', '60'])
    try:
        off = ports.v2x_offset(2, y, owner.pid, seed=7)
        first = 20000 + off
        lo = max(0, ports._ephemeral_high() + 1 - 20000)  # the whole block above the ephemeral range
        assert first > ports._ephemeral_high() and first + 3 <= 65535
        assert (off - lo) % ports.SLOT == 0
        lock = os.path.join(ports.LOCK_DIR, str(first))
        assert open(lock).read() == str(owner.pid)
        # the same seed tries the same slot first: taken, so another block is handed out
        assert ports.v2x_offset(2, y, owner.pid, seed=7) != off
        ports.release(owner.pid)
        assert not os.path.exists(lock)
    finally:
        owner.kill()
        owner.wait()
        ports.release(owner.pid)


def test_a_v2x_yaml_without_port_base_is_an_error(tmp_path):
    f = tmp_path / 'v2x.yaml'
    f.write_text('other: 1\n')
    try:
        ports.v2x_offset(1, str(f))
    except KeyError as e:
        assert 'port_base' in str(e)
    else:
        raise AssertionError('no error for a v2x.yaml without port_base')
