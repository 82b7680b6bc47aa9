"""Type stubs of the Rust extension (python/src/lib.rs)."""

from typing import Dict, List, Sequence, Tuple

KINDS: List[str]
COUPLINGS: List[str]
FMUS: List[str]
SYSTEMS: List[str]

def run(
    fmu_dir: str,
    kind: str,
    spectral_class: int,
    body_mass: float,
    duration: float,
    settle: float,
    step: float,
    seed: int,
    coupling: str,
    overrides: Sequence[Tuple[str, str]],
    record: Sequence[str],
) -> Tuple[Dict[str, float], List[str], bytes, List[bytes]]: ...
def criteria(a_floor: bytes, a_seat: bytes, r: bytes, step: float) -> Dict[str, float]: ...
def table1(
    fmu_dir: str, duration: float, threads: int
) -> List[Tuple[str, str, float, float, float, float, float]]: ...
def release_archives() -> None: ...
def transmissibility(a_floor: bytes, a_seat: bytes, step: float) -> List[bytes]: ...
