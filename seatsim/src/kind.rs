//! The seat kinds: one enum for the library, the command line (clap) and serde.

use std::fmt;
use std::str::FromStr;

/// A seat kind, named as in the SSP files, Table 1 and on the command line.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum Kind {
    Passive,
    SemiActive,
    Active,
}

impl Kind {
    /// The three, in Table 1's order.
    pub const ALL: [Kind; 3] = [Kind::Passive, Kind::SemiActive, Kind::Active];
    /// Their names, in the same order.
    pub const NAMES: [&'static str; 3] = ["passive", "semi-active", "active"];

    /// `passive`, `semi-active` or `active`.
    pub fn as_str(self) -> &'static str {
        Kind::NAMES[self as usize]
    }

    /// The seat's `suspension` parameter: 1, 2, 3.
    pub fn suspension(self) -> i32 {
        self as i32 + 1
    }

    /// The kind of a `suspension` parameter value.
    pub fn from_suspension(k: i32) -> Option<Kind> {
        usize::try_from(k - 1)
            .ok()
            .and_then(|i| Kind::ALL.get(i).copied())
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // `pad`, so that width and alignment apply as to a &str.
        f.pad(self.as_str())
    }
}

impl FromStr for Kind {
    type Err = crate::Error;

    fn from_str(s: &str) -> crate::Result<Kind> {
        Kind::ALL
            .into_iter()
            .find(|k| k.as_str() == s)
            .ok_or_else(|| crate::Error::UnknownKind(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back_and_match_clap_and_serde() {
        use clap::ValueEnum;
        for k in Kind::ALL {
            assert_eq!(k.as_str().parse::<Kind>().unwrap(), k);
            assert_eq!(k.to_string(), k.as_str());
            let clap = k.to_possible_value().unwrap();
            assert_eq!(clap.get_name(), k.as_str());
            assert_eq!(
                serde_json::to_string(&k).unwrap(),
                format!("\"{}\"", k.as_str())
            );
            assert_eq!(Kind::from_suspension(k.suspension()), Some(k));
        }
        assert_eq!(Kind::from_suspension(0), None);
        assert_eq!(Kind::from_suspension(4), None);
        assert_eq!(format!("{:>8}|", Kind::Active), "  active|");
    }

    #[test]
    fn a_name_that_is_no_seat_kind_is_an_error() {
        let e = "typo".parse::<Kind>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "\"typo\" is not a seat kind (passive, semi-active, active)"
        );
    }
}
