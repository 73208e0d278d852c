"""Signed frames as they go on the wire (issue 22), read and checked by tools the project did not
write: its_pcap signs the RSU's and the AVs' frames exactly as a run does (sec::signFrame, with
the tickets of a PKI made the way a run makes its own), and
- pycrate decodes each secured packet as an IEEE 1609.2 Ieee1609Dot2Data: signedData, the psid
  of the message inside (by its BTP port), the generation time, a CAM's generation location,
  the signer (the ticket, or its HashedId8 = the last 8 octets of SHA-256 of its COER), and the
  unsecured payload that is the rest of the GN frame;
- OpenSSL's command line verifies each message's signature with the public key exported from
  the station's PEM (openssl pkey -pubout), over 1609.2's digest SHA-256(SHA-256(tbsData) ||
  SHA-256(signer's certificate)) computed here from pycrate's COER, and refuses a changed one."""
import hashlib
import os
import shutil
import struct
import subprocess

import pytest
from pycrate_asn1dir import ITS_IEEE1609_2 as M

from coopdrive_tools import ROOT, cpp

OPENSSL = shutil.which('openssl')
PSID = {2001: 36, 2004: 137, 2003: 138, 2190: 10174, 2191: 10173, 2192: 10173}


def its_pcap(*args):
    p = subprocess.run([cpp.find('its_pcap')] + list(args), capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def frames(pcap):
    """The GN frames of a pcap (after the Ethernet header its_pcap writes)."""
    b = open(pcap, 'rb').read()
    assert struct.unpack('<I', b[:4])[0] == 0xa1b2c3d4
    link = struct.unpack('<I', b[20:24])[0]
    off, out = 24, []
    while off < len(b):
        _, _, incl, _ = struct.unpack('<IIII', b[off:off + 16])
        data = b[off + 16:off + 16 + incl]
        out.append(data[14:] if link == 1 else data)
        off += 16 + incl
    return out


def der(r, s):
    def integer(x):
        x = x.lstrip(b'\x00') or b'\x00'
        if x[0] & 0x80:
            x = b'\x00' + x
        return b'\x02' + bytes([len(x)]) + x
    body = integer(r) + integer(s)
    return b'\x30' + bytes([len(body)]) + body


def openssl_verifies(tmp, pem, digest, sig):
    pub = tmp / (os.path.basename(pem) + '.pub')
    if not pub.exists():
        p = subprocess.run([OPENSSL, 'pkey', '-in', pem, '-pubout', '-out', str(pub)], capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    (tmp / 'digest.bin').write_bytes(digest)
    (tmp / 'sig.der').write_bytes(sig)
    p = subprocess.run([OPENSSL, 'pkeyutl', '-verify', '-pubin', '-inkey', str(pub), '-in', str(tmp / 'digest.bin'),
                        '-sigfile', str(tmp / 'sig.der')], capture_output=True, text=True)
    return p.returncode == 0 and 'Success' in p.stdout


@pytest.mark.parametrize('who', ['rsu', 'avs'])
def test_pycrate_reads_and_openssl_verifies_the_signed_frames(tmp_path, who):
    assert OPENSSL is not None, 'openssl (Debian) is not installed: run scripts/install_deps.sh'
    pki = tmp_path / 'pki'
    pcap = str(tmp_path / 'signed.pcap')
    net = os.path.join(ROOT, 'test/data/grid3x3.net.xml')
    extra = ['--seconds', '3'] if who == 'rsu' else ['--seconds', '2', '--avs', '2']
    sent = its_pcap(who, net, pcap, *extra, '--pki', str(pki)).splitlines()
    got = frames(pcap)
    assert len(got) == len(sent) > 20
    certs = {n[:-5]: open(pki / n, 'rb').read() for n in os.listdir(pki) if n.endswith('.cert')}
    by_digest = {hashlib.sha256(c).digest()[-8:]: name for name, c in certs.items()}
    data = M.Ieee1609Dot2.Ieee1609Dot2Data
    tbs_t = M.Ieee1609Dot2.ToBeSignedData
    verified = with_ticket = 0
    for k, (line, f) in enumerate(zip(sent, got)):
        port = int(line.split('\t')[1])
        assert f[0] & 0x0f == 2, 'basic header: next header secured'
        data.from_coer(f[4:])
        v = data.get_val()
        assert v['protocolVersion'] == 3
        kind, sd = v['content']
        assert kind == 'signedData'
        h = sd['tbsData']['headerInfo']
        assert h['psid'] == PSID[port], (k, port, h)
        assert 'generationTime' in h
        assert ('generationLocation' in h) == (port == 2001), (k, port, h)
        inner_kind, inner = sd['tbsData']['payload']['data']['content']
        assert inner_kind == 'unsecuredData'
        # the rest of the GN frame: common header (next header BTP-B), SHB extended header, BTP-B
        assert inner[0] >> 4 == 2 and struct.unpack('>H', inner[8 + 28:8 + 30])[0] == port, (k, inner[:40].hex())
        signer_kind, signer = sd['signer']
        if signer_kind == 'certificate':
            with_ticket += 1
            M.Ieee1609Dot2.Certificate.set_val(signer[0])
            cert = M.Ieee1609Dot2.Certificate.to_coer()
            name = by_digest[hashlib.sha256(cert).digest()[-8:]]
            assert cert == certs[name]
        else:
            assert signer_kind == 'digest'
            name = by_digest[signer]  # a ticket of the PKI
        assert name == 'rsu' if who == 'rsu' else name in ('av1', 'av2'), (k, name)
        if k % 7 and signer_kind == 'digest':
            continue  # every 7th and each with its ticket through OpenSSL (a process each)
        tbs_t.set_val(sd['tbsData'])
        digest = hashlib.sha256(hashlib.sha256(tbs_t.to_coer()).digest() +
                                hashlib.sha256(certs[name]).digest()).digest()
        alg, sig = sd['signature']
        assert alg == 'ecdsaNistP256Signature' and sig['rSig'][0] == 'x-only'
        s = der(sig['rSig'][1], sig['sSig'])
        assert openssl_verifies(tmp_path, str(pki / (name + '.key.pem')), digest, s), (k, name)
        assert not openssl_verifies(tmp_path, str(pki / (name + '.key.pem')), bytes([digest[0] ^ 1]) + digest[1:], s)
        verified += 1
    assert with_ticket >= (3 if who == 'rsu' else 4) and verified >= 6, (with_ticket, verified)
