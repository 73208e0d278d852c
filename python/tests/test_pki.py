"""coopdrive_pki (issue 22): the PKI a run makes in its own folder, checked by tools the project
did not write. pycrate decodes every certificate; hashlib gives the HashedId8 the tool prints
(the last 8 octets of SHA-256 of the certificate's COER); and OpenSSL's command line verifies
each certificate's ECDSA signature by its issuer's public key (openssl pkey -pubout from the
issuer's PEM, openssl pkeyutl -verify over IEEE 1609.2's digest SHA-256(SHA-256(tbs) ||
SHA-256(issuer)), the issuer's part empty for the self-signed root)."""
import hashlib
import os
import shutil
import stat
import subprocess

import pytest
from pycrate_asn1dir import ITS_IEEE1609_2 as M

from coopdrive_tools import cpp

OPENSSL = shutil.which('openssl')


def pki(*args):
    return subprocess.run([cpp.find('coopdrive_pki')] + list(args), capture_output=True, text=True, timeout=60)


def der(r, s):
    """ECDSA-Sig-Value ::= SEQUENCE { r INTEGER, s INTEGER } in DER."""
    def integer(b):
        b = b.lstrip(b'\x00') or b'\x00'
        if b[0] & 0x80:
            b = b'\x00' + b
        return b'\x02' + bytes([len(b)]) + b
    body = integer(r) + integer(s)
    return b'\x30' + bytes([len(body)]) + body


def test_init_makes_a_pki_whose_chain_verifies_with_openssl(tmp_path):
    assert OPENSSL is not None, 'openssl (Debian) is not installed: run scripts/install_deps.sh'
    d = str(tmp_path / 'pki')
    p = pki('init', d, '--stations', 'rsu,av1,av2', '--hours', '24')
    assert p.returncode == 0, p.stderr
    for name in ('root', 'aa', 'rsu', 'av1', 'av2'):
        mode = stat.S_IMODE(os.stat(os.path.join(d, name + '.key.pem')).st_mode)
        assert mode == 0o600, (name, oct(mode))
    again = pki('init', d, '--stations', 'av1')
    assert again.returncode == 1 and 'already holds' in again.stderr
    cert = M.Ieee1609Dot2.Certificate
    tbs_t = M.Ieee1609Dot2.ToBeSignedCertificate
    issuer_of = {'root': None, 'aa': 'root', 'rsu': 'aa', 'av1': 'aa', 'av2': 'aa'}
    perms = {'rsu': [137, 138, 10174], 'av1': [36, 10173], 'av2': [36, 10173]}
    for name, issuer in issuer_of.items():
        raw = open(os.path.join(d, name + '.cert'), 'rb').read()
        cert.from_coer(raw)
        v = cert.get_val()
        assert v['toBeSigned']['id'] == ('name', name + ('.coopdrive' if name in ('root', 'aa') else ''))
        if name in perms:
            assert [x['psid'] for x in v['toBeSigned']['appPermissions']] == perms[name]
        shown = pki('show', os.path.join(d, name + '.cert'))
        assert shown.returncode == 0, shown.stderr
        assert shown.stdout.split('HashedId8 ')[1].strip() == hashlib.sha256(raw).hexdigest()[-16:]
        # the signature, by the issuer's key, checked by OpenSSL
        tbs_t.set_val(v['toBeSigned'])
        signer = b'' if issuer is None else open(os.path.join(d, issuer + '.cert'), 'rb').read()
        digest = hashlib.sha256(hashlib.sha256(tbs_t.to_coer()).digest() + hashlib.sha256(signer).digest()).digest()
        alg, sig = v['signature']
        assert alg == 'ecdsaNistP256Signature'
        r = sig['rSig'][1]
        (tmp_path / 'digest.bin').write_bytes(digest)
        (tmp_path / 'sig.der').write_bytes(der(r, sig['sSig']))
        pub = subprocess.run([OPENSSL, 'pkey', '-in', os.path.join(d, (issuer or name) + '.key.pem'), '-pubout',
                              '-out', str(tmp_path / 'pub.pem')], capture_output=True, text=True)
        assert pub.returncode == 0, pub.stderr
        ok = subprocess.run([OPENSSL, 'pkeyutl', '-verify', '-pubin', '-inkey', str(tmp_path / 'pub.pem'),
                             '-in', str(tmp_path / 'digest.bin'), '-sigfile', str(tmp_path / 'sig.der')],
                            capture_output=True, text=True)
        assert ok.returncode == 0 and 'Success' in ok.stdout, (name, ok.stdout, ok.stderr)
        (tmp_path / 'digest.bin').write_bytes(bytes([digest[0] ^ 1]) + digest[1:])
        bad = subprocess.run([OPENSSL, 'pkeyutl', '-verify', '-pubin', '-inkey', str(tmp_path / 'pub.pem'),
                              '-in', str(tmp_path / 'digest.bin'), '-sigfile', str(tmp_path / 'sig.der')],
                             capture_output=True, text=True)
        assert bad.returncode != 0, name


@pytest.mark.parametrize('args', [[], ['init'], ['init', '/tmp/x'], ['init', '/tmp/x', '--stations', 'a', '--hours', '0'],
                                  ['frobnicate']])
def test_a_bad_command_line_is_refused_with_the_usage(args):
    p = pki(*args)
    assert p.returncode == 2 and 'usage' in p.stderr, (args, p.returncode, p.stderr)


def test_a_file_that_is_not_a_certificate_is_an_error_naming_it(tmp_path):
    f = tmp_path / 'junk.cert'
    f.write_bytes(b'\x03\x81\x00')
    p = pki('show', str(f))
    assert p.returncode == 1 and 'junk.cert' in p.stderr


def test_coopdrive_pki_is_the_same_tool(tmp_path):
    """`coopdrive pki` (the tools' command) runs coopdrive_pki with its arguments and exit codes."""
    import sys
    cmd = [sys.executable, '-m', 'coopdrive_tools', 'pki']
    h = subprocess.run(cmd + ['--help'], capture_output=True, text=True, timeout=60)
    assert h.returncode == 0 and 'coopdrive_pki init <dir> --stations' in h.stdout, (h.stdout, h.stderr)
    d = str(tmp_path / 'pki')
    p = subprocess.run(cmd + ['init', d, '--stations', 'rsu,av1'], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert sorted(f for f in os.listdir(d) if f.endswith('.cert')) == ['aa.cert', 'av1.cert', 'root.cert', 'rsu.cert']
    bad = subprocess.run(cmd + ['frobnicate'], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and 'usage' in bad.stderr
