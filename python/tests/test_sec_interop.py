"""The stack's COER codec (include/coopdrive/v2x/oer.hpp) and its IEEE 1609.2 / ETSI TS 103 097
structures (include/coopdrive/v2x/sec/ieee1609dot2.hpp), through the its_codec tool, against
pycrate's ITS_IEEE1609_2 modules, an implementation the project did not write (issue 22,
"interoperability"). Both directions, on random values of Ieee1609Dot2Data and Certificate:

- ours -> pycrate: 300 of our random values decode in pycrate (from_coer) to the same JER, and
  pycrate's canonical encoding of that JER (to_coer) is our octets;
- pycrate -> ours: 300 values drawn here from pycrate's own type tree (its constraints, its
  optional components and alternatives), encoded by pycrate in COER, decode in ours to
  pycrate's JER and encode back to its octets.
What the stack does not describe (linkage data, geographic regions, encrypted data, nested
signed data) is not drawn: ours refuses a frame that holds it (checked below). DEFAULT
components are drawn absent or different from their default (COER leaves a default out).
"""
import json
import random
import subprocess

import pytest
from pycrate_asn1dir import ITS_IEEE1609_2 as M

from coopdrive_tools import cpp

TYPES = {'ieee1609dot2data': M.Ieee1609Dot2.Ieee1609Dot2Data, 'certificate': M.Ieee1609Dot2.Certificate}
# Components / alternatives the stack's description leaves out (uper::Unsupported).
NOT_DRAWN = {'linkageData', 'region', 'encryptedData', 'signedCertificateRequest', 'bitmapSsp', 'bitmapSspRange'}
DEFAULTS = {'minChainLength': 1, 'chainLengthRange': 0, 'eeType': (128, 8)}
N = 300


def its_codec(*args, stdin=None):
    p = subprocess.run([cpp.find('its_codec')] + list(args), input=stdin, capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return p.stdout.splitlines()


def _range(const, default_hi):
    if const is None or not const.root:
        return None, None
    r = const.root[0]
    if isinstance(r, int):
        return r, r
    return r.lb, (r.ub if r.ub is not None else default_hi)


def draw(t, rng, depth=0, name=''):
    """A random value of pycrate type t, inside its root constraints."""
    kind = t.TYPE
    if kind == 'INTEGER':
        lo, hi = _range(t._const_val, 2 ** 40)
        if lo is None:  # unconstrained (minChainLength, chainLengthRange)
            lo, hi = -2 ** 31, 2 ** 31 - 1
        hi = min(hi, 2 ** 63 - 1)  # Time64: ours holds 63 bits
        v = rng.choice([lo, hi, rng.randint(lo, hi), rng.randint(lo, hi)])
        if name in DEFAULTS and v == DEFAULTS[name]:
            v += 1
        return v
    if kind == 'BOOLEAN':
        return rng.random() < 0.5
    if kind == 'NULL':
        return 0
    if kind == 'ENUMERATED':
        return rng.choice(t._root)
    if kind == 'BIT STRING':
        lo, hi = _range(t._const_sz, 16)
        n = rng.randint(lo, min(hi, lo + 4))
        v = rng.getrandbits(n) if n else 0
        if name in DEFAULTS and (v, n) == DEFAULTS[name]:
            v ^= 1
        return (v, n)
    if kind in ('IA5String', 'UTF8String'):
        lo, hi = _range(t._const_sz, 8)
        lo = lo or 0
        return ''.join(chr(rng.randint(32, 126)) for _ in range(rng.randint(lo, min(hi, lo + 4))))
    if kind == 'OCTET STRING':
        lo, hi = _range(t._const_sz, 8)
        lo = lo or 0
        hi = hi if hi is not None else 8
        return bytes(rng.getrandbits(8) for _ in range(rng.randint(lo, min(hi, lo + 4))))
    if kind == 'SEQUENCE':
        v = {}
        for n in t._root:
            if n in t._root_opt and (n in NOT_DRAWN or n == 'data' or rng.random() < 0.5 or depth > 6):
                continue
            v[n] = draw(t._cont[n], rng, depth + 1, n)
        return v
    if kind == 'CHOICE':
        n = rng.choice([a for a in t._root if a not in NOT_DRAWN])
        return (n, draw(t._cont[n], rng, depth + 1, n))
    if kind == 'SEQUENCE OF':
        lo, hi = _range(t._const_sz, 3)
        lo = lo or 0
        k = rng.randint(lo, min(hi if hi is not None else 3, lo + (3 if depth < 4 else 1)))
        return [draw(t._cont, rng, depth + 1) for _ in range(k)]
    raise AssertionError('a type the test cannot draw: %s %s' % (t._name, kind))


def signed_with_payload(rng):
    """A signedData whose payload is an unsecured message (what TS 103 097 signs)."""
    t = TYPES['ieee1609dot2data']
    while True:
        v = draw(t, rng)
        if v['content'][0] == 'signedData':
            v['content'][1]['tbsData']['payload']['data'] = {
                'protocolVersion': 3, 'content': ('unsecuredData', bytes(rng.getrandbits(8) for _ in range(20)))}
            return v


@pytest.mark.parametrize('name', sorted(TYPES))
def test_our_values_decode_in_pycrate_and_its_encoding_is_ours(name):
    t = TYPES[name]
    lines = its_codec('random', name, '--seed', '20', '--count', str(N))
    assert len(lines) == N
    for i, line in enumerate(lines):
        hexed, jer = line.split('\t')
        t.from_coer(bytes.fromhex(hexed))
        assert json.loads(t.to_jer()) == json.loads(jer), i
        t.from_jer(jer)
        assert t.to_coer().hex() == hexed, i


@pytest.mark.parametrize('name', sorted(TYPES))
def test_pycrates_values_decode_in_ours_and_ours_encodes_them_back(name):
    t = TYPES[name]
    rng = random.Random(7)
    frames, expected = [], []
    for i in range(N):
        t.set_val(signed_with_payload(rng) if name == 'ieee1609dot2data' and i % 2 else draw(t, rng))
        frames.append(t.to_coer().hex())
        t.from_coer(bytes.fromhex(frames[-1]))  # as pycrate reads it: DEFAULTs written with their value
        expected.append(json.loads(t.to_jer()))
    decoded = its_codec('decode', name, stdin='\n'.join(frames) + '\n')
    assert len(decoded) == N
    for i, (got, want) in enumerate(zip(decoded, expected)):
        assert not got.startswith('error'), (i, got, frames[i])
        assert json.loads(got) == want, i
    assert its_codec('encode-check', name, stdin='\n'.join(frames) + '\n') == ['same'] * N


def test_what_the_stack_does_not_describe_is_refused_not_misread():
    t = TYPES['ieee1609dot2data']
    rng = random.Random(3)
    v = signed_with_payload(rng)
    inner = v['content'][1]['tbsData']['payload']['data']
    inner['content'] = ('signedData', signed_with_payload(rng)['content'][1])  # signed inside signed
    t.set_val(v)
    nested = t.to_coer().hex()
    c = TYPES['certificate']
    c.set_val(draw(c, rng))
    val = c.get_val()
    val['toBeSigned']['region'] = ('circularRegion', {'center': {'latitude': 0, 'longitude': 0}, 'radius': 10})
    c.set_val(val)
    region = c.to_coer().hex()
    out = its_codec('decode', 'ieee1609dot2data', stdin=nested + '\n')
    assert out[0].startswith('error: ') and 'payload.data.content' in out[0], out
    out = its_codec('decode', 'certificate', stdin=region + '\n')
    assert out[0].startswith('error: ') and 'region' in out[0], out
