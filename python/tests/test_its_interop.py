"""The stack's ETSI ITS UPER codec (include/coopdrive/v2x/uper.hpp; the CAM, SPATEM and MAPEM
in include/coopdrive/v2x/its/, through the its_codec tool) against pycrate's ETSI ITS ASN.1
modules, an implementation the project did not write (issue 20, "interoperability"). Both
directions, on random messages of each type:

- ours -> pycrate: 300 messages of our random values decode in pycrate to the same JER, and
  pycrate encodes that JER back to our octets;
- pycrate -> ours: 300 messages whose values are drawn here, from pycrate's own type tree
  (its constraints, its optional components and alternatives; not from our description),
  encode in pycrate and decode in ours to pycrate's JER, and ours encodes them back to its
  octets.
Regional extensions (open types whose content pycrate interprets by its own object set) are
left out on both sides. The CAM is pycrate's ITS_CAM_2: EN 302 637-2 V1.4.1 (protocolVersion 2)
with the ITS-Container version 2 it imports, as Wireshark dissects a protocolVersion 2 CAM.
"""
import json
import random
import subprocess

from pycrate_asn1dir import ITS, ITS_CAM_2

from coopdrive_tools import cpp

import pytest

TYPES = {'cam': ITS_CAM_2.CAM_PDU_Descriptions.CAM, 'spatem': ITS.SPATEM_PDU_Descriptions.SPATEM,
         'mapem': ITS.MAPEM_PDU_Descriptions.MAPEM}
# What carries a regional extension (an open type pycrate reads by its own object set): not drawn.
NOT_DRAWN = {'regional', 'preemptPriorityData'}
CAM = TYPES['cam']
N = 300


def its_codec(*args, stdin=None):
    p = subprocess.run([cpp.find('its_codec')] + list(args), input=stdin, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return p.stdout.splitlines()


def _range(const):
    r = const.root[0]
    if isinstance(r, int):
        return r, r
    return r.lb, r.ub


def draw(t, rng):
    """A random value of pycrate type t, inside its root constraints."""
    kind = t.TYPE
    if kind == 'INTEGER':
        lo, hi = _range(t._const_val)
        return rng.choice([lo, hi, rng.randint(lo, hi), rng.randint(lo, hi)])
    if kind == 'BOOLEAN':
        return rng.random() < 0.5
    if kind == 'ENUMERATED':
        return rng.choice(t._root)
    if kind == 'BIT STRING':
        lo, hi = _range(t._const_sz)
        n = rng.randint(lo, min(hi, lo + 4))
        return (rng.getrandbits(n) if n else 0, n)
    if kind == 'IA5String':
        lo, hi = _range(t._const_sz)
        return ''.join(chr(rng.randint(32, 126)) for _ in range(rng.randint(lo, min(hi, lo + 4))))
    if kind == 'OCTET STRING':
        lo, hi = _range(t._const_sz)
        return bytes(rng.getrandbits(8) for _ in range(rng.randint(lo, min(hi, lo + 4))))
    if kind == 'SEQUENCE':
        v = {}
        for name in t._root:
            if name in t._root_opt and (name in NOT_DRAWN or rng.random() < 0.5):
                continue
            v[name] = draw(t._cont[name], rng)
        return v
    if kind == 'CHOICE':
        name = rng.choice([n for n in t._root if n not in NOT_DRAWN])
        return (name, draw(t._cont[name], rng))
    if kind == 'SEQUENCE OF':
        lo, hi = _range(t._const_sz)
        return [draw(t._cont, rng) for _ in range(rng.randint(lo, min(hi, lo + 3)))]
    raise AssertionError('a type the test cannot draw: %s %s' % (t._name, kind))


@pytest.mark.parametrize('name', sorted(TYPES))
def test_our_messages_decode_in_pycrate_and_its_encoding_is_ours(name):
    t = TYPES[name]
    lines = its_codec('random', name, '--seed', '20', '--count', str(N))
    assert len(lines) == N
    for i, line in enumerate(lines):
        hexed, jer = line.split('\t')
        t.from_uper(bytes.fromhex(hexed))
        assert json.loads(t.to_jer()) == json.loads(jer), i
        t.from_jer(jer)
        assert t.to_uper().hex() == hexed, i


@pytest.mark.parametrize('name', sorted(TYPES))
def test_pycrates_messages_decode_in_ours_and_ours_encodes_them_back(name):
    t = TYPES[name]
    rng = random.Random(7)
    frames, expected = [], []
    for _ in range(N):
        t.set_val(draw(t, rng))
        frames.append(t.to_uper().hex())
        expected.append(json.loads(t.to_jer()))
    decoded = its_codec('decode', name, stdin='\n'.join(frames) + '\n')
    assert len(decoded) == N
    for i, (got, want) in enumerate(zip(decoded, expected)):
        assert not got.startswith('error'), (i, got, frames[i])
        assert json.loads(got) == want, i
    assert its_codec('encode-check', name, stdin='\n'.join(frames) + '\n') == ['same'] * N


def test_a_frame_that_is_not_a_cam_is_an_error_not_a_value():
    good = its_codec('random', 'cam', '--count', '1')[0].split('\t')[0]
    out = its_codec('decode', 'cam', stdin='%s\n%s\nzz\n' % (good[:10], good + '0000'))
    assert out[0].startswith('error: ') and 'frame ends' in out[0], out
    assert out[1].startswith('error: ') and 'followed by' in out[1], out
    assert out[2] == 'error: not hex'
