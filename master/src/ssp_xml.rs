//! The SSP 1.0 namespaces, resolved before an SSD or `.ssv` is mapped onto its serde types.
//!
//! quick-xml's serde mapping matches element names without their prefix and knows no
//! namespaces, so a vendor element such as `<oms:Elements>` would be taken for
//! `<ssd:Elements>`. [`resolve`] reads the document with a namespace-aware reader and
//! writes it again for the mapping: each element of an SSP namespace under its standard
//! prefix (`ssd:`, `ssc:`, `ssv:`, whatever prefix or default namespace the file binds the
//! namespace to), every element of another namespace or of none left out with its content
//! (SSP 1.0 lets annotations carry anything), and only the unqualified attributes, which are
//! the SSP ones. Values are copied as the file escapes them.

use quick_xml::events::{BytesEnd, BytesStart, Event};
use quick_xml::name::{Namespace, QName, ResolveResult};

/// `ssd:`, the system structure (the root of an SSD).
pub const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// `ssc:`, the elements the other two share (connector types, annotations).
pub const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// `ssv:`, parameter sets (the root of a `.ssv`).
pub const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

/// The standard prefix of an SSP namespace.
fn prefix(ns: &ResolveResult) -> Option<&'static str> {
    match ns {
        ResolveResult::Bound(Namespace(n)) => match *n {
            SSD => Some("ssd"),
            SSC => Some("ssc"),
            SSV => Some("ssv"),
            _ => None,
        },
        _ => None,
    }
}

/// What an element's name resolves to, for a message.
fn describe(ns: &ResolveResult) -> String {
    match ns {
        ResolveResult::Bound(Namespace(n)) => format!("in namespace {n}"),
        ResolveResult::Unbound => "in no namespace".into(),
        ResolveResult::Unknown(p) => format!("with the undeclared prefix {p}"),
    }
}

/// `xml` with its SSP elements under their standard prefixes and nothing else (see the
/// module). Its root must be `root` of the namespace `namespace` (SSD or SSV).
pub(crate) fn resolve(xml: &str, root: &str, namespace: &str) -> Result<String, String> {
    let mut reader = quick_xml::NsReader::from_str(xml);
    let mut out = quick_xml::Writer::new(Vec::with_capacity(xml.len()));
    let mut depth = 0usize;
    let mut seen_root = false;
    loop {
        let at = reader.buffer_position();
        let bad = |e: &dyn std::fmt::Display| format!("at byte {at}: {e}");
        let (ns, event) = reader.read_resolved_event().map_err(|e| bad(&e))?;
        let (p, what) = (prefix(&ns), describe(&ns));
        let ours = ns == ResolveResult::Bound(Namespace(namespace));
        let undeclared = matches!(ns, ResolveResult::Unknown(_));
        let empty = matches!(event, Event::Empty(_));
        let put = match event {
            Event::Start(e) | Event::Empty(e) if depth == 0 => {
                let local = e.local_name().as_ref().to_owned();
                if seen_root {
                    return Err(bad(&format!("a second root element <{local}>")));
                }
                seen_root = true;
                if !ours || local != root {
                    return Err(format!(
                        "the root element <{}> ({what}) is not {root} of {namespace}",
                        e.name().as_ref()
                    ));
                }
                Some(event_of(&e, p, empty)?)
            }
            Event::Start(e) | Event::Empty(e) => {
                if undeclared {
                    let name = e.name().as_ref().to_owned();
                    return Err(bad(&format!("element <{name}> {what}")));
                }
                if p.is_none() {
                    if !empty {
                        let name = e.name().as_ref().to_owned();
                        reader.read_to_end(QName(&name)).map_err(|e| bad(&e))?;
                    }
                    None
                } else {
                    Some(event_of(&e, p, empty)?)
                }
            }
            Event::End(e) => {
                depth -= 1;
                let local = e.local_name().as_ref().to_owned();
                let name = format!("{}:{local}", p.unwrap_or_default());
                Some(Event::End(BytesEnd::new(name)))
            }
            // Between SSP elements only whitespace is expected; copied as written.
            e @ (Event::Text(_) | Event::CData(_) | Event::GeneralRef(_)) => Some(e),
            Event::Eof => break,
            // Declarations, comments, processing instructions, DOCTYPE: nothing to map.
            _ => None,
        };
        if let Some(e) = put {
            if matches!(e, Event::Start(_)) {
                depth += 1;
            }
            out.write_event(e).map_err(|e| bad(&e))?;
        }
    }
    if !seen_root {
        return Err(format!("no root element (expected {root} of {namespace})"));
    }
    Ok(String::from_utf8(out.into_inner()).expect("copied from a str"))
}

/// The element under its standard prefix, with its unqualified attributes (namespace
/// declarations and other namespaces' attributes dropped).
fn event_of(e: &BytesStart, prefix: Option<&str>, empty: bool) -> Result<Event<'static>, String> {
    let local = e.local_name().as_ref().to_owned();
    let mut out = BytesStart::new(format!("{}:{local}", prefix.unwrap_or_default()));
    for a in e.attributes() {
        let a = a.map_err(|e| format!("<{local}>: {e}"))?;
        if a.key.prefix().is_none() && a.key.as_namespace_binding().is_none() {
            out.push_attribute(a);
        }
    }
    Ok(if empty {
        Event::Empty(out)
    } else {
        Event::Start(out)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prefixes_and_the_default_namespace_resolve_to_the_standard_ones() {
        let standard = resolve(
            &format!(
                r#"<ssd:SystemStructureDescription xmlns:ssd="{SSD}" xmlns:ssc="{SSC}" a="1">
<ssd:System><ssc:Real/></ssd:System></ssd:SystemStructureDescription>"#
            ),
            "SystemStructureDescription",
            SSD,
        )
        .unwrap();
        assert_eq!(
            standard,
            "<ssd:SystemStructureDescription a=\"1\">\n<ssd:System><ssc:Real/></ssd:System>\
             </ssd:SystemStructureDescription>"
        );
        let other = format!(
            r#"<SystemStructureDescription xmlns="{SSD}" xmlns:c="{SSC}" a="1">
<System><c:Real/></System></SystemStructureDescription>"#
        );
        assert_eq!(
            resolve(&other, "SystemStructureDescription", SSD).unwrap(),
            standard
        );
    }

    #[test]
    fn foreign_elements_and_attributes_are_left_out() {
        let xml = format!(
            r#"<s:ParameterSet xmlns:s="{SSV}" xmlns:v="urn:vendor" v:x="1" name="p">
<v:Parameters><s:Parameter/></v:Parameters><Parameters/><s:Parameters/></s:ParameterSet>"#
        );
        assert_eq!(
            resolve(&xml, "ParameterSet", SSV).unwrap(),
            "<ssv:ParameterSet name=\"p\">\n<ssv:Parameters/></ssv:ParameterSet>"
        );
    }

    #[test]
    fn a_root_of_another_namespace_or_name_is_refused() {
        let e = resolve(
            r#"<ssd:SystemStructureDescription xmlns:ssd="urn:other"/>"#,
            "SystemStructureDescription",
            SSD,
        )
        .unwrap_err();
        assert_eq!(
            e,
            "the root element <ssd:SystemStructureDescription> (in namespace urn:other) is not \
             SystemStructureDescription of http://ssp-standard.org/SSP1/SystemStructureDescription"
        );
        let e = resolve(
            "<SystemStructureDescription/>",
            "SystemStructureDescription",
            SSD,
        )
        .unwrap_err();
        assert!(e.contains("(in no namespace)"), "{e}");
        let e = resolve(
            &format!(r#"<ssv:ParameterSet xmlns:ssv="{SSV}"/>"#),
            "SystemStructureDescription",
            SSD,
        )
        .unwrap_err();
        assert!(
            e.contains(&format!("<ssv:ParameterSet> (in namespace {SSV})")),
            "{e}"
        );
        let e = resolve(
            &format!(r#"<ssd:SystemStructureDescription xmlns:ssd="{SSD}"><x:System/></ssd:SystemStructureDescription>"#),
            "SystemStructureDescription",
            SSD,
        )
        .unwrap_err();
        assert!(
            e.ends_with("element <x:System> with the undeclared prefix x"),
            "{e}"
        );
    }
}
