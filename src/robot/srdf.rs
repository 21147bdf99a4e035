//! MoveIt's Semantic Robot Description Format (SRDF), read against its URDF: planning
//! groups (chains, joints, links, subgroups), end effectors, named group states, passive
//! joints and the collision matrix (`disable_collisions`, and MoveIt 1.1's
//! `enable_collisions` and `disable_default_collisions`). `virtual_joint` is read and
//! ignored (the robot's root is the planning frame). Every name is checked against the
//! robot; errors name the file, the line and the element.

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};

use super::model::{FrameId, Robot};

/// Why an SRDF could not be read or does not fit its URDF.
#[derive(Debug, thiserror::Error)]
pub enum SrdfError {
    /// The file could not be read.
    #[error("cannot read SRDF file {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// Not well-formed XML.
    #[error("SRDF {origin} is not valid XML: {message}")]
    Parse {
        /// The file named.
        origin: String,
        /// The parser's message (with line and column).
        message: String,
    },
    /// An element that does not fit the robot or the format.
    #[error("SRDF {origin}, line {line}: <{element}>: {what}")]
    Invalid {
        /// The file named.
        origin: String,
        /// 1-based line of the element.
        line: u32,
        /// The element's tag.
        element: String,
        /// What is wrong and what was expected.
        what: String,
    },
}

/// A planning group resolved against the robot.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// The group's name.
    pub name: String,
    /// Configuration indices of the group's moving joints, in the robot's configuration
    /// order (mimic joints count as the joint they follow).
    pub joints: Vec<usize>,
    /// The group's links (indices of [`Robot::links`]), in topological order.
    pub links: Vec<usize>,
    /// For a group given by one chain: its base and tip links.
    pub chain: Option<(FrameId, FrameId)>,
}

/// An end effector: a group attached to a parent link of another group.
#[derive(Debug, Clone, PartialEq)]
pub struct EndEffector {
    /// The end effector's name.
    pub name: String,
    /// The link it is attached to.
    pub parent_link: FrameId,
    /// The end effector's own group (the hand).
    pub group: String,
    /// The group it is attached to (the arm), if named.
    pub parent_group: Option<String>,
}

/// A named configuration of one group (`<group_state>`).
#[derive(Debug, Clone, PartialEq)]
pub struct GroupState {
    /// The state's name (e.g. "home", "ready").
    pub name: String,
    /// The group it is defined for.
    pub group: String,
    /// (configuration index, value in rad or m).
    pub values: Vec<(usize, f64)>,
}

/// The semantic description of a robot.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Srdf {
    /// The file (or text) it was read from.
    pub origin: String,
    /// Planning groups in document order.
    pub groups: Vec<Group>,
    /// End effectors in document order.
    pub end_effectors: Vec<EndEffector>,
    /// Named group states in document order.
    pub group_states: Vec<GroupState>,
    /// Configuration indices of passive (unactuated) joints.
    pub passive_joints: Vec<usize>,
    /// Link pairs that never count as colliding, with the SRDF's reason.
    pub disabled: Vec<(usize, usize, String)>,
    /// Link pairs explicitly checked even though a default disables them.
    pub enabled: Vec<(usize, usize)>,
    /// Links whose collisions are disabled with every link by default.
    pub default_disabled: Vec<usize>,
}

impl Srdf {
    /// An empty description (no groups, no collision rules): what a URDF without an SRDF
    /// has.
    pub fn empty(origin: &str) -> Srdf {
        Srdf {
            origin: origin.to_string(),
            ..Srdf::default()
        }
    }

    /// Reads an SRDF file and resolves it against `robot`.
    pub fn from_file(path: impl AsRef<Path>, robot: &Robot) -> Result<Srdf, SrdfError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| SrdfError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Srdf::from_str(&text, &path.display().to_string(), robot)
    }

    /// Parses SRDF text; `origin` names it in errors.
    pub fn from_str(text: &str, origin: &str, robot: &Robot) -> Result<Srdf, SrdfError> {
        let doc = roxmltree::Document::parse(text).map_err(|e| SrdfError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        Reader {
            doc: &doc,
            origin,
            robot,
        }
        .read()
    }

    /// The group called `name`.
    pub fn group(&self, name: &str) -> Option<&Group> {
        self.groups.iter().find(|g| g.name == name)
    }

    /// The end effector called `name`.
    pub fn end_effector(&self, name: &str) -> Option<&EndEffector> {
        self.end_effectors.iter().find(|e| e.name == name)
    }

    /// Every value the group states called `name` give (over all groups; a later state
    /// overrides an earlier one for the same joint), or `None` if there is no such state.
    pub fn named_state(&self, name: &str) -> Option<Vec<(usize, f64)>> {
        let mut values: Vec<(usize, f64)> = Vec::new();
        let mut found = false;
        for s in self.group_states.iter().filter(|s| s.name == name) {
            found = true;
            for &(q, v) in &s.values {
                match values.iter_mut().find(|(p, _)| *p == q) {
                    Some(slot) => slot.1 = v,
                    None => values.push((q, v)),
                }
            }
        }
        found.then_some(values)
    }

    /// Names of the group states, each once, in document order.
    pub fn state_names(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for s in &self.group_states {
            if !out.contains(&s.name.as_str()) {
                out.push(&s.name);
            }
        }
        out
    }

    /// The link pairs that never count as colliding under MoveIt's rules: the disabled
    /// pairs, and every pair with a default-disabled link that is not explicitly enabled.
    /// Each with its reason.
    pub fn allowed_link_pairs(&self, robot: &Robot) -> Vec<(usize, usize, String)> {
        let key = |a: usize, b: usize| (a.min(b), a.max(b));
        let enabled: BTreeSet<(usize, usize)> =
            self.enabled.iter().map(|&(a, b)| key(a, b)).collect();
        let mut seen = BTreeSet::new();
        let mut out = Vec::new();
        for (a, b, why) in &self.disabled {
            if !enabled.contains(&key(*a, *b)) && seen.insert(key(*a, *b)) {
                out.push((*a, *b, why.clone()));
            }
        }
        for &l in &self.default_disabled {
            for other in 0..robot.links().len() {
                let k = key(l, other);
                if other != l && !enabled.contains(&k) && seen.insert(k) {
                    out.push((l, other, "disable_default_collisions".to_string()));
                }
            }
        }
        out
    }
}

struct Reader<'a, 'input> {
    doc: &'a roxmltree::Document<'input>,
    origin: &'a str,
    robot: &'a Robot,
}

impl Reader<'_, '_> {
    fn invalid(&self, node: roxmltree::Node<'_, '_>, what: String) -> SrdfError {
        SrdfError::Invalid {
            origin: self.origin.to_string(),
            line: self.doc.text_pos_at(node.range().start).row,
            element: node.tag_name().name().to_string(),
            what,
        }
    }

    fn attr<'n>(&self, node: roxmltree::Node<'n, '_>, name: &str) -> Result<&'n str, SrdfError> {
        node.attribute(name)
            .ok_or_else(|| self.invalid(node, format!("the attribute '{name}' is missing")))
    }

    fn link(&self, node: roxmltree::Node<'_, '_>, name: &str) -> Result<usize, SrdfError> {
        let n = self.attr(node, name)?;
        self.robot.frame(n).map(|f| f.0).map_err(|_| {
            self.invalid(
                node,
                format!(
                    "{name} '{n}' is not a link of the URDF '{}'",
                    self.robot.name()
                ),
            )
        })
    }

    /// The joint index (into `Robot::joints`) called `name`.
    fn joint(&self, node: roxmltree::Node<'_, '_>, name: &str) -> Result<usize, SrdfError> {
        self.robot
            .joints()
            .iter()
            .position(|j| j.name == name)
            .ok_or_else(|| {
                self.invalid(
                    node,
                    format!(
                        "joint '{name}' is not a joint of the URDF '{}'",
                        self.robot.name()
                    ),
                )
            })
    }

    fn read(&self) -> Result<Srdf, SrdfError> {
        let root = self.doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(self.invalid(root, "the root element must be <robot>".into()));
        }
        let mut out = Srdf::empty(self.origin);
        // Groups first (subgroups may be named before they are defined).
        let group_nodes: Vec<_> = root
            .children()
            .filter(|n| n.is_element() && n.tag_name().name() == "group")
            .collect();
        let mut by_name: HashMap<&str, roxmltree::Node<'_, '_>> = HashMap::new();
        for &g in &group_nodes {
            let name = self.attr(g, "name")?;
            if by_name.insert(name, g).is_some() {
                return Err(self.invalid(g, format!("group '{name}' is defined twice")));
            }
        }
        for &g in &group_nodes {
            let mut links = BTreeSet::new();
            let mut stack = Vec::new();
            let chain = self.collect_group(g, &by_name, &mut links, &mut stack)?;
            let links: Vec<usize> = links.into_iter().collect();
            let mut joints: Vec<usize> = links
                .iter()
                .filter_map(|&l| self.robot.links()[l].parent_joint)
                .filter_map(|j| self.robot.joints()[j].driver().map(|(q, _)| q))
                .collect();
            joints.sort_unstable();
            joints.dedup();
            out.groups.push(Group {
                name: self.attr(g, "name")?.to_string(),
                joints,
                links,
                chain,
            });
        }
        for node in root.children().filter(|n| n.is_element()) {
            match node.tag_name().name() {
                "group" | "virtual_joint" => {}
                "end_effector" => {
                    let group = self.attr(node, "group")?;
                    if !by_name.contains_key(group) {
                        return Err(self.invalid(node, format!("group '{group}' is not defined")));
                    }
                    let parent_group = node.attribute("parent_group");
                    if let Some(pg) = parent_group {
                        if !by_name.contains_key(pg) {
                            return Err(
                                self.invalid(node, format!("parent_group '{pg}' is not defined"))
                            );
                        }
                    }
                    out.end_effectors.push(EndEffector {
                        name: self.attr(node, "name")?.to_string(),
                        parent_link: FrameId(self.link(node, "parent_link")?),
                        group: group.to_string(),
                        parent_group: parent_group.map(str::to_string),
                    });
                }
                "group_state" => out.group_states.push(self.group_state(node, &out)?),
                "passive_joint" => {
                    let j = self.joint(node, self.attr(node, "name")?)?;
                    if let Some((q, _)) = self.robot.joints()[j].driver() {
                        if !out.passive_joints.contains(&q) {
                            out.passive_joints.push(q);
                        }
                    }
                }
                "disable_collisions" => {
                    let (a, b) = (self.link(node, "link1")?, self.link(node, "link2")?);
                    let reason = node.attribute("reason").unwrap_or("").to_string();
                    out.disabled.push((a, b, reason));
                }
                "enable_collisions" => {
                    let (a, b) = (self.link(node, "link1")?, self.link(node, "link2")?);
                    out.enabled.push((a, b));
                }
                "disable_default_collisions" => {
                    out.default_disabled.push(self.link(node, "link")?);
                }
                other => {
                    return Err(self.invalid(
                        node,
                        format!(
                            "unknown element '{other}'; expected group, group_state, end_effector, virtual_joint, passive_joint, disable_collisions, enable_collisions or disable_default_collisions"
                        ),
                    ))
                }
            }
        }
        Ok(out)
    }

    /// Adds the links of group `g` to `links`; returns its chain if it is one chain.
    fn collect_group<'n>(
        &self,
        g: roxmltree::Node<'n, '_>,
        by_name: &HashMap<&str, roxmltree::Node<'n, '_>>,
        links: &mut BTreeSet<usize>,
        stack: &mut Vec<String>,
    ) -> Result<Option<(FrameId, FrameId)>, SrdfError> {
        let name = self.attr(g, "name")?.to_string();
        if stack.contains(&name) {
            return Err(self.invalid(
                g,
                format!(
                    "group '{name}' contains itself (through {})",
                    stack.join(" -> ")
                ),
            ));
        }
        stack.push(name);
        let mut chains = Vec::new();
        let mut other = 0;
        for c in g.children().filter(|n| n.is_element()) {
            match c.tag_name().name() {
                "chain" => {
                    let base = self.link(c, "base_link")?;
                    let tip = self.link(c, "tip_link")?;
                    let mut l = tip;
                    let mut path = vec![tip];
                    while l != base {
                        match self.robot.parent_link(l) {
                            Some(p) => {
                                l = p;
                                path.push(p);
                            }
                            None => {
                                return Err(self.invalid(
                                    c,
                                    format!(
                                        "base_link '{}' is not an ancestor of tip_link '{}'",
                                        self.attr(c, "base_link")?,
                                        self.attr(c, "tip_link")?
                                    ),
                                ))
                            }
                        }
                    }
                    links.extend(path);
                    chains.push((FrameId(base), FrameId(tip)));
                }
                "joint" => {
                    let j = self.joint(c, self.attr(c, "name")?)?;
                    links.insert(self.robot.joints()[j].child);
                    other += 1;
                }
                "link" => {
                    links.insert(self.link(c, "name")?);
                    other += 1;
                }
                "group" => {
                    let sub = self.attr(c, "name")?;
                    let node = *by_name.get(sub).ok_or_else(|| {
                        self.invalid(c, format!("subgroup '{sub}' is not defined"))
                    })?;
                    self.collect_group(node, by_name, links, stack)?;
                    other += 1;
                }
                t => {
                    return Err(self.invalid(
                        c,
                        format!("unknown group member '{t}'; expected chain, joint, link or group"),
                    ))
                }
            }
        }
        stack.pop();
        Ok(if chains.len() == 1 && other == 0 {
            Some(chains[0])
        } else {
            None
        })
    }

    fn group_state(
        &self,
        node: roxmltree::Node<'_, '_>,
        sofar: &Srdf,
    ) -> Result<GroupState, SrdfError> {
        let name = self.attr(node, "name")?.to_string();
        let group = self.attr(node, "group")?.to_string();
        let g = sofar
            .group(&group)
            .ok_or_else(|| self.invalid(node, format!("group '{group}' is not defined")))?;
        let mut values = Vec::new();
        for c in node
            .children()
            .filter(|n| n.is_element() && n.tag_name().name() == "joint")
        {
            let jn = self.attr(c, "name")?;
            let j = self.joint(c, jn)?;
            let joint = &self.robot.joints()[j];
            let text = self.attr(c, "value")?;
            let value: f64 = text.trim().parse().map_err(|_| {
                self.invalid(c, format!("joint '{jn}' value '{text}' is not a number"))
            })?;
            if !value.is_finite() || value < joint.lower || value > joint.upper {
                return Err(self.invalid(
                    c,
                    format!(
                        "joint '{jn}' value {value} is outside its URDF limits [{}, {}]",
                        joint.lower, joint.upper
                    ),
                ));
            }
            // A mimic joint's value is derived; a state naming one is only checked.
            match (joint.active, joint.mimic) {
                (Some(q), _) => {
                    if !g.joints.contains(&q) {
                        return Err(
                            self.invalid(c, format!("joint '{jn}' is not in group '{group}'"))
                        );
                    }
                    values.push((q, value));
                }
                (None, Some(_)) => {}
                (None, None) => {
                    return Err(self.invalid(c, format!("joint '{jn}' is fixed")));
                }
            }
        }
        Ok(GroupState {
            name,
            group,
            values,
        })
    }
}
