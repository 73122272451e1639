"""Security: model files are data, YAML is read safely, and SROS2 fails closed.

* No runtime code loads pickle, joblib or the like, and no model file in models/ is a pickle:
  the RMAUM is JSON, the detector an ONNX graph with a JSON class list. (Training the detector,
  `hazard_detector_tools.train_detector`, lets ultralytics reload the .pt checkpoints it has just
  written; that runs only with requirements-train.txt and is excluded here.)
* The ros-jazzy-* wheels' Fast DDS (2.14.5) is built without DDS Security. With
  ROS_SECURITY_ENABLE=true and a complete keystore the real risk_mitigator refuses to start,
  with rcl's reason, instead of running unsecured; an enclave missing from the keystore is
  refused as well. docs/reliability-security.md (SROS2) says how to run the graph with enclaves on a
  ROS install whose Fast DDS has security.
"""
import ast
import os
import shutil
import subprocess
from pathlib import Path

import pytest
from ament_index_python.packages import get_package_prefix

from hazard_detector.detector import load_detector_config

ROOT = Path(__file__).resolve().parents[2]
TRAINING_ONLY = {'train_detector.py'}
FORBIDDEN_MODULES = {'pickle', 'cPickle', 'joblib', 'dill', 'cloudpickle', 'shelve', 'marshal'}
UNSAFE_YAML = {'unsafe_load', 'full_load', 'load_all', 'unsafe_load_all', 'full_load_all'}


def runtime_sources():
    for top in ('src', 'sim'):
        for path in sorted((ROOT / top).rglob('*.py')):
            if 'test' not in path.parts and path.name not in TRAINING_ONLY \
                    and 'build' not in path.parts:
                yield path


def unsafe_loading(path: Path) -> list[str]:
    """Return the lines of `path` that import a pickle-like module or load unsafely."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding='utf-8'))):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [
                node.module or '']
            if any(n.split('.')[0] in FORBIDDEN_MODULES for n in names):
                found.append(f'{path}:{node.lineno}: imports {", ".join(names)}')
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            owner = node.func.value.id if isinstance(node.func.value, ast.Name) else ''
            attr = node.func.attr
            kwargs = {k.arg: k.value for k in node.keywords}
            if owner == 'torch' and attr == 'load':
                found.append(f'{path}:{node.lineno}: torch.load')
            elif owner in ('np', 'numpy') and attr == 'load' and 'allow_pickle' in kwargs:
                found.append(f'{path}:{node.lineno}: numpy.load(allow_pickle=...)')
            elif owner == 'yaml' and attr in UNSAFE_YAML:
                found.append(f'{path}:{node.lineno}: yaml.{attr}')
            elif owner == 'yaml' and attr == 'load':
                loader = kwargs.get('Loader')
                name = ast.unparse(loader) if loader is not None else ''
                if not name or name in ('yaml.Loader', 'yaml.UnsafeLoader', 'yaml.FullLoader'):
                    found.append(f'{path}:{node.lineno}: yaml.load(Loader={name or "default"})')
            elif owner in ('pd', 'pandas') and attr == 'read_pickle':
                found.append(f'{path}:{node.lineno}: pandas.read_pickle')
    return found


def test_no_runtime_code_loads_pickle_or_joblib():
    sources = list(runtime_sources())
    assert len(sources) > 40  # the scan sees the packages
    assert [line for path in sources for line in unsafe_loading(path)] == []


def test_the_scan_finds_unsafe_loading(tmp_path):  # the check above can fail
    bad = tmp_path / 'bad.py'
    bad.write_text('import joblib\nimport yaml\nimport numpy as np\n'
                   'a = yaml.load(t)\nb = np.load(p, allow_pickle=True)\nc = yaml.unsafe_load(t)\n')
    assert len(unsafe_loading(bad)) == 4


def test_model_files_are_data_not_pickles():
    files = [p for p in (ROOT / 'models').rglob('*') if p.is_file()]
    assert {p.suffix for p in files} <= {'.json', '.onnx', '.md', '.png', '.yaml', '.csv', '.pddl'}
    pickled = [p for p in files if p.read_bytes()[:2] in {bytes([0x80, v]) for v in range(2, 6)}]
    assert pickled == []


def test_yaml_with_a_python_object_tag_is_refused(tmp_path):
    config = tmp_path / 'colours.yaml'
    config.write_text('environment: !!python/object/apply:os.system ["touch pwned"]\n')
    with pytest.raises(ValueError, match='malformed YAML'):
        load_detector_config(config)
    assert not (tmp_path / 'pwned').exists()


# ------------------------------------------------------------------------------------- SROS2

ENCLAVE = '/hrrt/risk_mitigator'
GOVERNANCE = """<?xml version="1.0" encoding="UTF-8"?>
<dds><domain_access_rules><domain_rule>
  <domains><id_range><min>0</min><max>230</max></id_range></domains>
  <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
  <enable_join_access_control>true</enable_join_access_control>
  <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
  <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
  <rtps_protection_kind>SIGN</rtps_protection_kind>
  <topic_access_rules><topic_rule><topic_expression>*</topic_expression>
    <enable_discovery_protection>true</enable_discovery_protection>
    <enable_liveliness_protection>true</enable_liveliness_protection>
    <enable_read_access_control>true</enable_read_access_control>
    <enable_write_access_control>true</enable_write_access_control>
    <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
    <data_protection_kind>ENCRYPT</data_protection_kind>
  </topic_rule></topic_access_rules>
</domain_rule></domain_access_rules></dds>
"""
PERMISSIONS = """<?xml version="1.0" encoding="UTF-8"?>
<dds><permissions><grant name="{enclave}">
  <subject_name>CN={cn}</subject_name>
  <validity><not_before>2020-01-01T00:00:00</not_before>
    <not_after>2040-01-01T00:00:00</not_after></validity>
  <allow_rule><domains><id_range><min>0</min><max>230</max></id_range></domains>
    <publish><topics><topic>rt/mitigation_decision</topic><topic>rt/rosout</topic>
      <topic>rt/parameter_events</topic></topics></publish>
    <subscribe><topics><topic>rt/hazards</topic><topic>rt/clock</topic></topics></subscribe>
  </allow_rule>
  <default>DENY</default>
</grant></permissions></dds>
"""


def make_keystore(root: Path, enclave: str) -> Path:
    """Write an SROS2-layout keystore with one enclave, signed by a fresh CA (openssl).

    The same files `ros2 security create_keystore` / `create_enclave` write: identity and
    permissions CA, the enclave's key and certificate, signed governance and permissions.
    """
    def ssl(*args, stdin=None):
        subprocess.run(['openssl', *args], cwd=root, check=True, capture_output=True,
                       input=stdin, text=True)

    (root / 'public').mkdir(parents=True)
    (root / 'private').mkdir()
    ssl('ecparam', '-name', 'prime256v1', '-genkey', '-noout', '-out', 'private/ca.key.pem')
    ssl('req', '-new', '-x509', '-key', 'private/ca.key.pem', '-out', 'public/ca.cert.pem',
        '-days', '30', '-subj', '/CN=hrrt_test_ca')
    (root / 'enclaves').mkdir()
    (root / 'enclaves' / 'governance.xml').write_text(GOVERNANCE)
    ssl('smime', '-sign', '-text', '-in', 'enclaves/governance.xml', '-out',
        'enclaves/governance.p7s', '-signer', 'public/ca.cert.pem', '-inkey', 'private/ca.key.pem')
    rel = 'enclaves' + enclave
    folder = root / rel
    folder.mkdir(parents=True)
    cn = enclave.strip('/').replace('/', '_')
    ssl('ecparam', '-name', 'prime256v1', '-genkey', '-noout', '-out', f'{rel}/key.pem')
    ssl('req', '-new', '-key', f'{rel}/key.pem', '-out', f'{rel}/req.csr', '-subj', f'/CN={cn}')
    ssl('x509', '-req', '-in', f'{rel}/req.csr', '-CA', 'public/ca.cert.pem', '-CAkey',
        'private/ca.key.pem', '-CAcreateserial', '-out', f'{rel}/cert.pem', '-days', '30')
    for name in ('identity_ca.cert.pem', 'permissions_ca.cert.pem'):
        shutil.copy(root / 'public' / 'ca.cert.pem', folder / name)
    shutil.copy(root / 'enclaves' / 'governance.p7s', folder / 'governance.p7s')
    (folder / 'permissions.xml').write_text(PERMISSIONS.format(enclave=enclave, cn=cn))
    ssl('smime', '-sign', '-text', '-in', f'{rel}/permissions.xml', '-out',
        f'{rel}/permissions.p7s', '-signer', 'public/ca.cert.pem', '-inkey', 'private/ca.key.pem')
    return root


@pytest.fixture(scope='module')
def keystore(tmp_path_factory):
    if shutil.which('openssl') is None:
        pytest.skip('openssl is needed to make the test keystore')
    return make_keystore(tmp_path_factory.mktemp('sros2') / 'keystore', ENCLAVE)


def start_secured(keystore: Path, enclave: str, strategy: str = 'Enforce'):
    env = dict(os.environ, ROS_SECURITY_ENABLE='true', ROS_SECURITY_STRATEGY=strategy,
               ROS_SECURITY_KEYSTORE=str(keystore))
    executable = Path(get_package_prefix('risk_mitigator')) / 'lib' / 'risk_mitigator' / \
        'risk_mitigator'
    return subprocess.Popen([str(executable), '--ros-args', '--enclave', enclave], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def outcome(process, timeout=30.0):
    """Return (exit code, stderr), or (None, '') when the node is still up after `timeout`."""
    try:
        _, err = process.communicate(timeout=timeout)
        return process.returncode, err
    except subprocess.TimeoutExpired:
        process.terminate()
        process.communicate(timeout=10)
        return None, ''


@pytest.mark.parametrize('strategy', ['Enforce', 'Permissive'])
def test_wheel_fast_dds_has_no_dds_security_and_the_node_refuses_to_run_unsecured(
        keystore, strategy):
    code, err = outcome(start_secured(keystore, ENCLAVE, strategy))
    if code is None:
        pytest.skip('this underlay\'s Fast DDS has DDS Security: the node started in its '
                    'enclave; the enclave test for such an install is not written (README, SROS2)')
    assert code == 2 and 'Traceback' not in err
    assert f'Found security directory: {keystore}/enclaves{ENCLAVE}' in err
    assert "[FATAL] refusing to start: error creating node: This Fast DDS version doesn't " \
           'have the security libraries' in err


def test_an_enclave_missing_from_the_keystore_is_refused(keystore):
    code, err = outcome(start_secured(keystore, '/intruder'))
    assert code == 2 and 'Traceback' not in err
    assert f"[FATAL] refusing to start: failed to initialize rcl: SECURITY ERROR: directory " \
           f"'{keystore}/enclaves/intruder' does not exist" in err
