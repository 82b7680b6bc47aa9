//! The units a model may declare, with their SI base-unit exponents for `UnitDefinitions`.

/// SI base-unit exponents `[kg, m, s, A, K]` of every unit a model may declare.
pub const UNITS: &[(&str, [i32; 5])] = &[
    ("1", [0, 0, 0, 0, 0]),
    ("kg", [1, 0, 0, 0, 0]),
    ("m", [0, 1, 0, 0, 0]),
    ("s", [0, 0, 1, 0, 0]),
    ("A", [0, 0, 0, 1, 0]),
    ("K", [0, 0, 0, 0, 1]),
    ("m/s", [0, 1, -1, 0, 0]),
    ("m/s2", [0, 1, -2, 0, 0]),
    ("m2", [0, 2, 0, 0, 0]),
    ("m3", [0, 3, 0, 0, 0]),
    ("Hz", [0, 0, -1, 0, 0]),
    ("N", [1, 1, -2, 0, 0]),
    ("N/m", [1, 0, -2, 0, 0]),
    ("N.s/m", [1, 0, -1, 0, 0]),
    ("N/A", [1, 1, -2, -1, 0]),
    ("N/A2", [1, 1, -2, -2, 0]),
    ("N.s/(m.A)", [1, 0, -1, -1, 0]),
    ("Pa", [1, -1, -2, 0, 0]),
    ("J", [1, 2, -2, 0, 0]),
    ("J/(kg.K)", [0, 2, -2, 0, -1]),
    ("V", [1, 2, -3, -1, 0]),
    ("A/V", [-1, -2, 3, 2, 0]),
    ("m2/V", [-1, 0, 3, 1, 0]),
    ("kg/s", [1, 0, -1, 0, 0]),
];

pub fn unit_exponents(name: &str) -> Option<[i32; 5]> {
    UNITS.iter().find(|(n, _)| *n == name).map(|(_, e)| *e)
}
