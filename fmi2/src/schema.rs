//! The closed sets of `modelDescription.xml` attributes (FMI 2.0, 2.2.7), by their XML names.

use serde::{Deserialize, Serialize};

macro_rules! xml_enum {
    ($(#[$m:meta])* $name:ident { $($variant:ident = $xml:literal,)* }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
        pub enum $name {
            $( #[serde(rename = $xml)] $variant, )*
        }

        impl $name {
            pub const ALL: &[$name] = &[$($name::$variant),*];

            pub const fn xml_name(self) -> &'static str {
                match self {
                    $( $name::$variant => $xml, )*
                }
            }
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.xml_name())
            }
        }
    };
}

xml_enum! {
    /// `causality`; `local` where absent.
    Causality {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
}

xml_enum! {
    /// `variability`; `continuous` where absent.
    Variability {
        Constant = "constant",
        Fixed = "fixed",
        Tunable = "tunable",
        Discrete = "discrete",
        Continuous = "continuous",
    }
}

xml_enum! {
    /// `initial`; its default depends on causality and variability.
    Initial {
        Exact = "exact",
        Approx = "approx",
        Calculated = "calculated",
    }
}

#[allow(clippy::derivable_impls)] // the enum is a macro's
impl Default for Causality {
    fn default() -> Self {
        Causality::Local
    }
}

#[allow(clippy::derivable_impls)] // the enum is a macro's
impl Default for Variability {
    fn default() -> Self {
        Variability::Continuous
    }
}

impl Initial {
    /// The default for a causality and variability (`None`: no `initial` allowed).
    pub fn default_for(c: Causality, v: Variability) -> Option<Initial> {
        match (c, v) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
            // calculatedParameter, and local or output of any other variability.
            _ => Some(Initial::Calculated),
        }
    }

    /// The values allowed for a causality and variability.
    pub fn allowed(c: Causality, v: Variability) -> &'static [Initial] {
        use Initial::*;
        match (c, v) {
            (Causality::Input | Causality::Independent, _) => &[],
            (_, Variability::Constant) | (Causality::Parameter, _) => &[Exact],
            (Causality::CalculatedParameter, _)
            | (Causality::Local, Variability::Fixed | Variability::Tunable) => {
                &[Calculated, Approx]
            }
            _ => &[Exact, Approx, Calculated],
        }
    }
}

impl Variability {
    /// The variabilities a causality allows (the table of 2.2.7).
    pub fn allowed(c: Causality) -> &'static [Variability] {
        use Variability::*;
        match c {
            Causality::Parameter | Causality::CalculatedParameter => &[Fixed, Tunable],
            Causality::Input => &[Discrete, Continuous],
            Causality::Output => &[Constant, Discrete, Continuous],
            Causality::Independent => &[Continuous],
            Causality::Local => Variability::ALL,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_initial_is_an_allowed_one() {
        for &c in Causality::ALL {
            for &v in Variability::allowed(c) {
                let allowed = Initial::allowed(c, v);
                match Initial::default_for(c, v) {
                    Some(i) => assert!(allowed.contains(&i), "{c} {v}: {i}"),
                    None => assert!(allowed.is_empty(), "{c} {v}"),
                }
            }
        }
    }
}
