//! One wire spelling: every enum value of a request or a response is snake_case, like the
//! field names (`elastic_plastic`, `energy_quadrature`, `gamma_alumina`). The kebab-case
//! spellings of earlier versions are refused with a message that names the new one.

/// "`elastic-plastic` is now spelled `elastic_plastic`" when `value` is the old (kebab-case)
/// spelling of one of the `known` values; `None` otherwise.
pub fn respelled<'a>(value: &str, known: impl IntoIterator<Item = &'a str>) -> Option<String> {
    if !value.contains('-') {
        return None;
    }
    let new = value.replace('-', "_");
    known
        .into_iter()
        .any(|k| k == new)
        .then(|| format!("`{value}` is now spelled `{new}`"))
}

#[cfg(test)]
mod tests {
    use super::respelled;

    #[test]
    fn names_the_new_spelling_of_a_known_value_only() {
        let known = ["elastic_plastic", "hertz"];
        assert_eq!(
            respelled("elastic-plastic", known).as_deref(),
            Some("`elastic-plastic` is now spelled `elastic_plastic`")
        );
        assert_eq!(respelled("elastic_plastic", known), None);
        assert_eq!(respelled("plastic-elastic", known), None);
        assert_eq!(respelled("hertz", known), None);
    }
}
