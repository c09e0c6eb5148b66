//! The repository's layout, checked on its Rust sources (std only: this
//! package has no dev-dependencies). It reads every `.rs` file under `src/`,
//! `tests/`, `benches/` and `examples/` of each package (the root package,
//! `crates/*`, `fmu-pack`), with comments, strings and character literals
//! blanked out, and fails, naming the files, when
//!
//! * **two files import each other.** Each source tree (a package's `src/`;
//!   its `tests/`, `benches/` or `examples/`, where every top-level file is a
//!   crate root; a folder of those with a `main.rs`, which is a crate root of
//!   its own) maps its files to module paths: `lib.rs`, `main.rs` and the
//!   top-level test files are the root `[]`, `a.rs` and `a/mod.rs` are
//!   `[a]`, `a/b.rs` is `[a, b]`; an inline `mod name { … }` extends the
//!   path inside its braces. A file *imports* module `m` when one of its
//!   `use` paths (groups expanded) or one of its qualified paths starting
//!   with `crate::`, `super::` or `self::` reaches `m`: the path is resolved
//!   from the file's module, and the deepest module of the tree it passes
//!   through is the one imported (`crate::a::b::Thing` imports `[a, b]` if
//!   `a/b.rs` exists, else `[a]`). A `use` path that starts with a plain
//!   name imports the child module of that name if there is one, and is an
//!   external crate otherwise. `mod` declarations are not imports, and
//!   neither is a path between a module and one of its ancestors: a parent
//!   declares and re-exports its children, a child uses what its parent
//!   holds (`use super::*`), which is how Rust nests modules, not a cycle.
//!   Two files whose modules are not nested in each other and that import
//!   each other are a cycle. (`$crate` paths inside `macro_rules!` name the
//!   defining crate at the expansion site and are skipped.)
//! * **a folder under `crates/` is not named like its package**
//!   (`[package] name` of its `Cargo.toml`);
//! * **`unsafe` appears as code outside `crates/fmi2-export`**, the FMI layer
//!   where every `unsafe` of the FMUs lives. One exception: the tests and
//!   benchmarks of `crates/bearing-rotor-fmu` load the packed FMU and call
//!   its C functions through `libloading` and `fmi-sys` (and the speed
//!   benchmark reads the allocator's statistics through `libc`), which only
//!   `unsafe` can do; its `src/` may not.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The package folders: the root, `crates/*` and `fmu-pack`.
fn packages() -> Vec<PathBuf> {
    let root = root();
    let mut packages = vec![root.clone(), root.join("fmu-pack")];
    packages.extend(subfolders(&root.join("crates")));
    packages
}

fn subfolders(dir: &Path) -> Vec<PathBuf> {
    let mut folders: Vec<PathBuf> = fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_dir())
                .collect()
        })
        .unwrap_or_default();
    folders.sort();
    folders
}

/// The `.rs` files under `dir`, recursively, leaving out the folders
/// `skip` names.
fn rust_files(dir: &Path, skip: &BTreeSet<PathBuf>) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let Ok(entries) = fs::read_dir(dir) else {
        return files;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            if !skip.contains(&path) {
                files.extend(rust_files(&path, skip));
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
    files
}

/// A source tree: its folder, whether its top-level files are all crate
/// roots (tests, benches, examples) or only `lib.rs`/`main.rs` are (`src`),
/// and its files.
struct Tree {
    dir: PathBuf,
    top_level_roots: bool,
    files: Vec<PathBuf>,
}

fn trees(package: &Path) -> Vec<Tree> {
    let mut trees = Vec::new();
    let src = package.join("src");
    if src.is_dir() {
        trees.push(Tree {
            files: rust_files(&src, &BTreeSet::new()),
            dir: src,
            top_level_roots: false,
        });
    }
    for kind in ["tests", "benches", "examples"] {
        let dir = package.join(kind);
        if !dir.is_dir() {
            continue;
        }
        // A folder with a main.rs is a target of its own.
        let own: BTreeSet<PathBuf> = subfolders(&dir)
            .into_iter()
            .filter(|d| d.join("main.rs").is_file())
            .collect();
        for target in &own {
            trees.push(Tree {
                files: rust_files(target, &BTreeSet::new()),
                dir: target.clone(),
                top_level_roots: false,
            });
        }
        trees.push(Tree {
            files: rust_files(&dir, &own),
            dir,
            top_level_roots: true,
        });
    }
    trees
}

/// The module path of `file` in `tree`.
fn module_path(tree: &Tree, file: &Path) -> Vec<String> {
    let relative = file.strip_prefix(&tree.dir).expect("a file of the tree");
    let mut parts: Vec<String> = relative
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let last = parts.pop().expect("a file name");
    let stem = last.trim_end_matches(".rs").to_string();
    if parts.is_empty() {
        let is_root = tree.top_level_roots || stem == "lib" || stem == "main";
        return if is_root { Vec::new() } else { vec![stem] };
    }
    if stem != "mod" {
        parts.push(stem);
    }
    parts
}

/// The source with comments, string literals and character literals
/// replaced by spaces (newlines kept), so that only code is left.
fn code_only(source: &str) -> String {
    let chars: Vec<char> = source.chars().collect();
    let mut out = String::with_capacity(source.len());
    let blank = |c: char| if c == '\n' { '\n' } else { ' ' };
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < chars.len() && chars[i] != '\n' {
                out.push(' ');
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < chars.len() {
                if chars[i] == '/' && chars.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if chars[i] == '*' && chars.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
        } else if (c == 'r' || (c == 'b' && next == Some('r')))
            && !previous_is_identifier(&chars, i)
            && raw_string_start(&chars, i + usize::from(c == 'b') + 1).is_some()
        {
            let start = i + usize::from(c == 'b') + 1;
            let hashes = raw_string_start(&chars, start).expect("checked");
            let closing: Vec<char> = std::iter::once('"')
                .chain(std::iter::repeat_n('#', hashes))
                .collect();
            let body = start + hashes + 1;
            let mut j = body;
            while j < chars.len() && chars[j..].iter().take(closing.len()).ne(closing.iter()) {
                j += 1;
            }
            let end = (j + closing.len()).min(chars.len());
            for &ch in &chars[i..end] {
                out.push(blank(ch));
            }
            i = end;
        } else if c == '"' {
            out.push(' ');
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                if chars[i] == '\\' {
                    out.push(' ');
                    i += 1;
                }
                if i < chars.len() {
                    out.push(blank(chars[i]));
                    i += 1;
                }
            }
            out.push(' ');
            i += 1;
        } else if c == '\'' {
            // A character literal ('x', '\n', '\u{1F600}') or a lifetime.
            let literal_end = if next == Some('\\') {
                (i + 2..chars.len()).find(|&j| chars[j] == '\'')
            } else if chars.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            match literal_end {
                Some(end) => {
                    for _ in i..=end {
                        out.push(' ');
                    }
                    i = end + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

fn previous_is_identifier(chars: &[char], i: usize) -> bool {
    i > 0 && (chars[i - 1].is_alphanumeric() || chars[i - 1] == '_')
}

/// The number of `#` of a raw string whose `#…"` starts at `i`, if one does.
fn raw_string_start(chars: &[char], i: usize) -> Option<usize> {
    let hashes = chars[i.min(chars.len())..]
        .iter()
        .take_while(|&&c| c == '#')
        .count();
    (chars.get(i + hashes) == Some(&'"')).then_some(hashes)
}

/// A token of code: an identifier or keyword, `::`, or one other character.
#[derive(Debug, Clone, PartialEq)]
enum Token {
    Word(String),
    PathSeparator,
    Punct(char),
}

fn tokens(code: &str) -> Vec<Token> {
    let chars: Vec<char> = code.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            tokens.push(Token::Word(chars[start..i].iter().collect()));
        } else if c == ':' && chars.get(i + 1) == Some(&':') {
            tokens.push(Token::PathSeparator);
            i += 2;
        } else {
            if !c.is_whitespace() {
                tokens.push(Token::Punct(c));
            }
            i += 1;
        }
    }
    tokens
}

/// A path a file names, with the inline modules it sits in.
struct NamedPath {
    inline_modules: Vec<String>,
    segments: Vec<String>,
    in_use: bool,
}

/// Every `use` path (groups expanded, aliases and globs dropped) and every
/// qualified path that starts with `crate`, `super` or `self`.
fn named_paths(tokens: &[Token]) -> Vec<NamedPath> {
    let mut paths = Vec::new();
    // Inline modules: (name, brace depth inside it).
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    while i < tokens.len() {
        let modules = || inline.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
        match &tokens[i] {
            Token::Punct('{') => depth += 1,
            Token::Punct('}') => {
                depth = depth.saturating_sub(1);
                if inline.last().is_some_and(|(_, d)| *d > depth) {
                    inline.pop();
                }
            }
            Token::Word(w) if w == "mod" => {
                if let (Some(Token::Word(name)), Some(Token::Punct('{'))) =
                    (tokens.get(i + 1), tokens.get(i + 2))
                {
                    depth += 1;
                    inline.push((name.clone(), depth));
                    i += 3;
                    continue;
                }
            }
            Token::Word(w) if w == "use" => {
                let end = (i..tokens.len())
                    .find(|&j| tokens[j] == Token::Punct(';'))
                    .unwrap_or(tokens.len());
                for segments in expand_use(&tokens[i + 1..end]) {
                    paths.push(NamedPath {
                        inline_modules: modules(),
                        segments,
                        in_use: true,
                    });
                }
                i = end + 1;
                continue;
            }
            Token::Word(w)
                if ["crate", "super", "self"].contains(&w.as_str())
                    && tokens.get(i + 1) == Some(&Token::PathSeparator)
                    && !(i > 0
                        && matches!(tokens[i - 1], Token::Punct('$') | Token::PathSeparator)) =>
            {
                let mut segments = vec![w.clone()];
                let mut j = i + 1;
                while tokens.get(j) == Some(&Token::PathSeparator) {
                    match tokens.get(j + 1) {
                        Some(Token::Word(next)) => {
                            segments.push(next.clone());
                            j += 2;
                        }
                        _ => break,
                    }
                }
                paths.push(NamedPath {
                    inline_modules: modules(),
                    segments,
                    in_use: false,
                });
                i = j;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    paths
}

/// The paths of a `use` tree (`a::{b, c::{d as e, *}}` → `a::b`, `a::c::d`,
/// `a::c`); `$crate` trees give none.
fn expand_use(tree: &[Token]) -> Vec<Vec<String>> {
    fn expand(tree: &[Token], prefix: &[String], out: &mut Vec<Vec<String>>) {
        let mut path = prefix.to_vec();
        let mut i = 0;
        while i < tree.len() {
            match &tree[i] {
                Token::Word(w) if w == "as" => break,
                Token::Word(w) if w == "self" && !path.is_empty() => {}
                Token::Word(w) => path.push(w.clone()),
                Token::PathSeparator => {}
                Token::Punct('{') => {
                    let inner = &tree[i + 1..matching_brace(tree, i)];
                    for item in split_top_level(inner) {
                        expand(item, &path, out);
                    }
                    return;
                }
                Token::Punct('$') => return,
                Token::Punct(_) => {}
            }
            i += 1;
        }
        if !path.is_empty() {
            out.push(path);
        }
    }
    // `pub`, `pub(crate)` and the like before the tree.
    let mut start = 0;
    if tree.first() == Some(&Token::Word("pub".into())) {
        start = 1;
        if tree.get(1) == Some(&Token::Punct('(')) {
            start = (1..tree.len())
                .find(|&j| tree[j] == Token::Punct(')'))
                .map_or(tree.len(), |j| j + 1);
        }
    }
    let mut out = Vec::new();
    expand(&tree[start.min(tree.len())..], &[], &mut out);
    out
}

fn matching_brace(tokens: &[Token], open: usize) -> usize {
    let mut depth = 0;
    for (j, t) in tokens.iter().enumerate().skip(open) {
        match t {
            Token::Punct('{') => depth += 1,
            Token::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    return j;
                }
            }
            _ => {}
        }
    }
    tokens.len()
}

fn split_top_level(tokens: &[Token]) -> Vec<&[Token]> {
    let mut items = Vec::new();
    let (mut depth, mut start) = (0, 0);
    for (j, t) in tokens.iter().enumerate() {
        match t {
            Token::Punct('{') => depth += 1,
            Token::Punct('}') => depth -= 1,
            Token::Punct(',') if depth == 0 => {
                items.push(&tokens[start..j]);
                start = j + 1;
            }
            _ => {}
        }
    }
    items.push(&tokens[start..]);
    items
}

/// The module of the tree that `path`, named in module `here`, reaches:
/// the deepest existing module along it; `None` for an external crate or a
/// path that leaves the crate.
fn resolve(
    path: &NamedPath,
    here: &[String],
    modules: &BTreeSet<Vec<String>>,
) -> Option<Vec<String>> {
    let segments = &path.segments;
    let (mut base, rest) = match segments.first()?.as_str() {
        "crate" => (Vec::new(), &segments[1..]),
        "self" => (here.to_vec(), &segments[1..]),
        "super" => {
            let supers = segments.iter().take_while(|s| *s == "super").count();
            if supers > here.len() {
                return None;
            }
            (here[..here.len() - supers].to_vec(), &segments[supers..])
        }
        first if path.in_use => {
            let mut child = here.to_vec();
            child.push(first.to_string());
            if !modules.contains(&child) {
                return None; // an external crate
            }
            (here.to_vec(), &segments[..])
        }
        _ => return None,
    };
    let mut deepest = base.clone();
    for segment in rest {
        base.push(segment.clone());
        if modules.contains(&base) {
            deepest = base.clone();
        }
    }
    Some(deepest)
}

fn is_prefix(a: &[String], b: &[String]) -> bool {
    a.len() <= b.len() && a == &b[..a.len()]
}

fn relative(path: &Path) -> String {
    path.strip_prefix(root())
        .unwrap_or(path)
        .display()
        .to_string()
}

/// The pairs of files of `tree` that import each other.
fn import_cycles(tree: &Tree) -> Vec<String> {
    let module_of: BTreeMap<PathBuf, Vec<String>> = tree
        .files
        .iter()
        .map(|f| (f.clone(), module_path(tree, f)))
        .collect();
    let modules: BTreeSet<Vec<String>> = module_of.values().cloned().collect();
    let mut imports: BTreeSet<(Vec<String>, Vec<String>)> = BTreeSet::new();
    let mut file_of: BTreeMap<Vec<String>, PathBuf> = BTreeMap::new();
    for (file, module) in &module_of {
        file_of
            .entry(module.clone())
            .or_insert_with(|| file.clone());
        let source = fs::read_to_string(file).expect("a readable source file");
        for path in named_paths(&tokens(&code_only(&source))) {
            let mut here = module.clone();
            here.extend(path.inline_modules.iter().cloned());
            let Some(target) = resolve(&path, &here, &modules) else {
                continue;
            };
            // Nested modules (a module and its ancestors) are structure.
            if is_prefix(&target, module) || is_prefix(module, &target) {
                continue;
            }
            imports.insert((module.clone(), target));
        }
    }
    imports
        .iter()
        .filter(|(a, b)| a < b && imports.contains(&(b.clone(), a.clone())))
        .map(|(a, b)| {
            format!(
                "{} and {} import each other",
                relative(&file_of[a]),
                relative(&file_of[b])
            )
        })
        .collect()
}

#[test]
fn no_two_files_import_each_other() {
    let cycles: Vec<String> = packages()
        .iter()
        .flat_map(|p| trees(p))
        .flat_map(|t| import_cycles(&t))
        .collect();
    assert!(cycles.is_empty(), "import cycles:\n{}", cycles.join("\n"));
}

/// The `name` of the `[package]` table of a Cargo.toml.
fn package_name(manifest: &str) -> Option<String> {
    let mut in_package = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_package = line == "[package]";
        } else if in_package {
            if let Some(value) = line.strip_prefix("name") {
                let value = value.trim_start().strip_prefix('=')?.trim();
                return Some(value.trim_matches('"').to_string());
            }
        }
    }
    None
}

#[test]
fn every_folder_under_crates_is_named_like_its_package() {
    let mut wrong = Vec::new();
    for folder in subfolders(&root().join("crates")) {
        let manifest = fs::read_to_string(folder.join("Cargo.toml")).unwrap_or_default();
        let folder_name = folder.file_name().unwrap().to_string_lossy().into_owned();
        match package_name(&manifest) {
            Some(name) if name == folder_name => {}
            Some(name) => wrong.push(format!("{} holds package {name}", relative(&folder))),
            None => wrong.push(format!("{} has no [package] name", relative(&folder))),
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn unsafe_code_lives_in_the_fmi_layer_only() {
    let root = root();
    let fmi_layer = root.join("crates/fmi2-export");
    let fmu = root.join("crates/bearing-rotor-fmu");
    let mut found = Vec::new();
    for package in packages().iter().filter(|p| **p != fmi_layer) {
        for tree in trees(package) {
            let may_load_the_fmu = *package == fmu && tree.dir != fmu.join("src");
            if may_load_the_fmu {
                continue;
            }
            for file in &tree.files {
                let source = fs::read_to_string(file).expect("a readable source file");
                let code = code_only(&source);
                let lines: Vec<usize> = code
                    .lines()
                    .enumerate()
                    .filter(|(_, line)| tokens(line).contains(&Token::Word("unsafe".into())))
                    .map(|(n, _)| n + 1)
                    .collect();
                if !lines.is_empty() {
                    found.push(format!("{} (lines {lines:?})", relative(file)));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "unsafe outside crates/fmi2-export:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_checks_see_what_they_look_for() {
    let code = code_only(
        "// unsafe here\nlet s = \"unsafe { }\"; let c = '\"'; let r = r#\"unsafe\"#;\n/* unsafe /* nested */ */ fn f<'a>() {}\n",
    );
    assert!(
        !tokens(&code).contains(&Token::Word("unsafe".into())),
        "{code}"
    );
    assert!(code.contains("fn f<'a>()"), "{code}");
    let uses = expand_use(&tokens("pub(crate) crate::a::{b, c::{d as e, *}, self}"));
    let expected: Vec<Vec<String>> = [
        vec!["crate", "a", "b"],
        vec!["crate", "a", "c", "d"],
        vec!["crate", "a", "c"],
        vec!["crate", "a"],
    ]
    .iter()
    .map(|p| p.iter().map(|s| s.to_string()).collect())
    .collect();
    assert_eq!(uses, expected);
    // In `a.rs`, inside `mod tests { … }`, `super::` is `a` itself.
    let paths = named_paths(&tokens(
        "mod tests { use super::b; } fn g() { crate::c::d(); }",
    ));
    assert_eq!(paths[0].inline_modules, ["tests"]);
    let modules: BTreeSet<Vec<String>> = [vec![], vec!["a".to_string()], vec!["c".to_string()]]
        .into_iter()
        .collect();
    let here = ["a".to_string(), "tests".to_string()];
    assert_eq!(
        resolve(&paths[0], &here, &modules),
        Some(vec!["a".to_string()])
    );
    assert_eq!(
        resolve(&paths[1], &["a".to_string()], &modules),
        Some(vec!["c".to_string()])
    );
    assert_eq!(
        package_name("[package]\nname = \"x-y\"\n"),
        Some("x-y".into())
    );
}
