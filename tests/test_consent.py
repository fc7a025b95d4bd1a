"""Consent forms, the encrypted identity store, the registry and withdrawal."""

import pytest

from analysis.sessions import load_sessions
from consent.forms import REQUIRED_SECTIONS, ConsentFormError, example_form_path, load_form
from consent.identity import IdentityStore, IdentityStoreError
from consent.registry import StudyRegistry, WithdrawnError
from motion_core.errors import ParameterError

from .study_fixture import CONSENT_VALUES as VALUES


def test_example_form_has_every_section_and_a_version():
    form = load_form("example")
    assert all(f"## {s}" in form.body for s in REQUIRED_SECTIONS)
    import hashlib
    assert form.version == hashlib.sha256(example_form_path().read_bytes()).hexdigest()
    with pytest.raises(ParameterError, match=r"placeholders not filled: compensation, duration_minutes"):
        form.text()
    filled = form.fill(**VALUES)
    assert "{{" not in filled.text() and "Dr R" in filled.text()


def test_form_prints_as_html_and_pdf(tmp_path):
    form = load_form("example").fill(**VALUES)
    html = form.html()
    assert "<h2>Right to withdraw</h2>" in html and form.version in html and "Signature" in html
    pdf = form.pdf(tmp_path / "form.pdf")
    assert pdf.read_bytes().startswith(b"%PDF") and pdf.stat().st_size > 2000


def test_a_form_missing_sections_is_refused(tmp_path):
    text = example_form_path().read_text().replace("## Risks", "## Hazards").replace("## Compensation", "## Pay")
    (tmp_path / "f.md").write_text(text)
    with pytest.raises(ConsentFormError, match=r"^f.md: missing sections \(as '## ' headings\): Risks, Compensation$"):
        load_form(tmp_path / "f.md")
    (tmp_path / "g.md").write_text("# no header\n")
    with pytest.raises(ConsentFormError, match=r"g.md line 1: a consent form starts with a YAML header"):
        load_form(tmp_path / "g.md")


def test_identity_store_is_encrypted_at_rest(tmp_path):
    store = IdentityStore(tmp_path / "private" / "ids.enc", tmp_path / "keys" / "id.key")
    store.add("P001", {"name": "Grace Hopper", "email": "grace@navy.mil", "phone": ""})
    raw = (tmp_path / "private" / "ids.enc").read_bytes()
    assert b"Grace" not in raw and b"grace@" not in raw
    assert store.get("P001") == {"name": "Grace Hopper", "email": "grace@navy.mil"}
    assert oct((tmp_path / "keys" / "id.key").stat().st_mode & 0o777) == "0o600"
    with pytest.raises(IdentityStoreError, match=r"encrypted with a key that is not at .*other.key"):
        IdentityStore(tmp_path / "private" / "ids.enc", tmp_path / "other.key").load()
    (tmp_path / "wrong.key").write_bytes(__import__("cryptography.fernet").fernet.Fernet.generate_key())
    with pytest.raises(IdentityStoreError, match=r"cannot be decrypted with the key"):
        IdentityStore(tmp_path / "private" / "ids.enc", tmp_path / "wrong.key").load()


def make_registry(tmp_path):
    return StudyRegistry(tmp_path / "data", key_file=tmp_path / "key", study="t")


def test_registry_keeps_identity_out_of_the_data_and_withdraws(tmp_path):
    reg = make_registry(tmp_path)
    form = load_form("example")
    assert reg.next_id() == "P001"
    reg.record_consent("P001", form, experimenter="RA", age=30, gender="male",
                       identity={"name": "Alan Turing", "email": "alan@bletchley.uk"})
    reg.record_consent("P002", form, experimenter="RA", age=41, gender="female", identity={})
    sess = tmp_path / "data" / "sub-P001" / "ses-1" / "beh"
    sess.mkdir(parents=True)
    (sess / "sub-P001_ses-1_task-t_beh.tsv").write_text("participant_id\tresponse\nP001\t3\n")
    for path in (tmp_path / "data").rglob("*"):
        if path.is_file():
            assert "Alan" not in path.read_text() and "bletchley" not in path.read_text()
    assert reg.next_id() == "P003"
    assert len(load_sessions(tmp_path / "data")) == 1
    removed = reg.withdraw("P001")
    assert removed == {"files": 1, "consent_records": 1, "identity": True}
    assert not (tmp_path / "data" / "sub-P001").exists()
    assert [r["participant_id"] for r in reg.participants()] == ["P002"]
    assert all(r.get("participant_id") != "P001" for r in reg.consent_records())
    tomb = (tmp_path / "data" / "withdrawn.tsv").read_text().splitlines()
    assert tomb[0] == "participant_id\ttime\tstatus"
    assert [line.split("\t")[::2] for line in tomb[1:]] == [["sub-P001", "pending"], ["sub-P001", "complete"]]
    assert reg.next_id() == "P003"  # a withdrawn id is never reused
    with pytest.raises(WithdrawnError, match=r"participant P001 withdrew on"):
        reg.record_consent("P001", form, experimenter="RA", age=30, gender="male", identity={})
    # data of a withdrawn id put back: analysis refuses it
    sess.mkdir(parents=True)
    (sess / "sub-P001_ses-1_task-t_beh.tsv").write_text("participant_id\tresponse\nP001\t3\n")
    with pytest.raises(WithdrawnError, match=r"participant P001 has withdrawn; their data must not be analysed"):
        load_sessions(tmp_path / "data")
    status = {r["participant_id"]: r["status"] for r in reg.status()}
    assert status["P002"] == "active" and status["P001"].startswith("withdrawn")


def test_refusal_keeps_only_its_time(tmp_path):
    reg = make_registry(tmp_path)
    reg.record_refusal()
    (record,) = reg.consent_records()
    assert set(record) == {"decision", "time"} and record["decision"] == "refused"


@pytest.mark.parametrize("age, gender, message", [
    ("abc", "male", r"age must be a whole number of years from 5 to 120; got 'abc'"),
    (200, "male", r"got 200"),
    (30, "robot", r"gender must be one of 'female', 'male'"),
])
def test_participant_fields_are_validated(tmp_path, age, gender, message):
    with pytest.raises(ParameterError, match=message):
        make_registry(tmp_path).record_consent("P001", load_form("example"), experimenter="", age=age,
                                               gender=gender, identity={})


def test_private_folder_must_be_outside_the_data(tmp_path):
    with pytest.raises(ParameterError, match=r"must not contain each other"):
        StudyRegistry(tmp_path / "data", tmp_path / "data" / "private")


def test_withdrawing_an_unknown_id(tmp_path):
    with pytest.raises(ParameterError, match=r"no participant P009 in"):
        make_registry(tmp_path).withdraw("P009")
