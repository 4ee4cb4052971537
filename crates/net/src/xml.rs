//! A streaming walk over an XML file's elements, with line numbers, for the parsers.
//!
//! Each start or empty element is handed to a visitor with its attributes and the
//! names of the elements it sits in; a malformed file, a mismatched end tag or a file
//! that ends inside an element (truncated) is a [`NetError::Parse`] naming file and
//! line.

use crate::NetError;
use quick_xml::events::Event;
use quick_xml::Reader;
use std::path::Path;

/// One element as the visitor sees it.
#[derive(Debug, Clone)]
pub struct Element<'a> {
    /// Tag name.
    pub name: &'a str,
    /// Attributes, in file order, values unescaped.
    pub attrs: Vec<(String, String)>,
    /// 1-based line of the tag.
    pub line: usize,
    /// Names of the enclosing elements, outermost first.
    pub parents: &'a [String],
    /// The file.
    pub file: &'a Path,
}

impl Element<'_> {
    /// An attribute's value.
    pub fn get(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The innermost enclosing element.
    pub fn parent(&self) -> Option<&str> {
        self.parents.last().map(String::as_str)
    }

    /// An error at this element.
    pub fn err(&self, message: impl Into<String>) -> NetError {
        NetError::Parse {
            file: self.file.display().to_string(),
            line: self.line,
            message: format!("<{}>: {}", self.name, message.into()),
        }
    }

    /// A required attribute.
    pub fn req(&self, key: &str) -> Result<&str, NetError> {
        self.get(key)
            .ok_or_else(|| self.err(format!("missing attribute {key:?}")))
    }

    /// A required number.
    pub fn num(&self, key: &str) -> Result<f64, NetError> {
        self.parse_num(key, self.req(key)?)
    }

    /// An optional number.
    pub fn opt_num(&self, key: &str) -> Result<Option<f64>, NetError> {
        self.get(key).map(|v| self.parse_num(key, v)).transpose()
    }

    fn parse_num(&self, key: &str, v: &str) -> Result<f64, NetError> {
        match v.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(self.err(format!("attribute {key}={v:?} is not a finite number"))),
        }
    }
}

/// Line starts of `text`, for byte offset → line.
fn line_of(starts: &[usize], pos: usize) -> usize {
    starts.partition_point(|&s| s <= pos)
}

/// Walks every element of `text` (the contents of `file`).
pub fn walk(
    file: &Path,
    text: &str,
    mut visit: impl FnMut(&Element<'_>) -> Result<(), NetError>,
) -> Result<(), NetError> {
    let starts: Vec<usize> = std::iter::once(0)
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    let mut r = Reader::from_str(text);
    let mut stack: Vec<String> = Vec::new();
    let perr = |pos: usize, message: String| NetError::Parse {
        file: file.display().to_string(),
        line: line_of(&starts, pos),
        message,
    };
    loop {
        let before = r.buffer_position() as usize;
        let ev = r
            .read_event()
            .map_err(|e| perr(r.error_position() as usize, format!("malformed XML: {e}")))?;
        match ev {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                let mut attrs = Vec::new();
                for a in e.attributes() {
                    let a =
                        a.map_err(|err| perr(before, format!("<{name}>: bad attribute: {err}")))?;
                    let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
                    let value = a
                        .unescape_value()
                        .map_err(|err| perr(before, format!("<{name}> {key}: {err}")))?
                        .into_owned();
                    attrs.push((key, value));
                }
                // The tag starts after any whitespace read before it.
                let at = before + text[before..].find('<').unwrap_or(0);
                let el = Element {
                    name: &name,
                    attrs,
                    line: line_of(&starts, at),
                    parents: &stack,
                    file,
                };
                visit(&el)?;
                if matches!(ev, Event::Start(_)) {
                    stack.push(name);
                }
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => {
                if let Some(open) = stack.last() {
                    return Err(perr(
                        text.len(),
                        format!("the file ends inside <{open}> (truncated?)"),
                    ));
                }
                return Ok(());
            }
            _ => {}
        }
    }
}

/// Reads a file for [`walk`].
pub fn read(file: &Path) -> Result<String, NetError> {
    std::fs::read_to_string(file).map_err(|e| NetError::Io {
        file: file.display().to_string(),
        message: e.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_parents_and_truncation() {
        let text = "<?xml version=\"1.0\"?>\n<a>\n  <b x=\"1\"/>\n  <c>\n    <d y=\"&lt;2\"/>\n  </c>\n</a>\n";
        let mut seen = Vec::new();
        walk(Path::new("t.xml"), text, |e| {
            seen.push((
                e.name.to_string(),
                e.line,
                e.parents.join("/"),
                e.attrs.clone(),
            ));
            Ok(())
        })
        .unwrap();
        assert_eq!(seen[1].0, "b");
        assert_eq!(seen[1].1, 3);
        assert_eq!(seen[3].2, "a/c");
        assert_eq!(seen[3].3[0].1, "<2");
        assert_eq!(seen[3].1, 5);
        let e = walk(Path::new("t.xml"), &text[..40], |_| Ok(())).unwrap_err();
        assert!(
            e.to_string().contains("t.xml") && e.to_string().contains("truncated"),
            "{e}"
        );
        let e = walk(Path::new("t.xml"), "<a>\n<b>\n</a>", |_| Ok(())).unwrap_err();
        assert!(e.to_string().contains("t.xml:3"), "{e}");
    }
}
