//! The URDF kinematic tree: link poses at zero joint positions, and which joints lie between
//! two links.
//!
//! Poses are resolved through the whole chain (any depth, in any direction: a `base_footprint`
//! may be the root above `base_link` or a child below it), by composing joint origins down from
//! the root and then expressing everything in whichever frame the caller asks for.

use std::collections::BTreeMap;

use urdf_rs::{JointType, Robot};

use super::error::UrdfError;
use super::transform::Transform3;

/// Index of a link's place in the tree, with each link's pose relative to the root.
#[derive(Debug)]
pub struct LinkTree<'a> {
    robot: &'a Robot,
    by_name: BTreeMap<&'a str, usize>,
    /// For each link, the index of the joint whose child it is (None for the root).
    parent_joint: Vec<Option<usize>>,
    /// For each link, its pose in the root link's frame with all joints at position zero.
    in_root: Vec<Transform3>,
}

impl<'a> LinkTree<'a> {
    /// Indexes `robot`, refusing anything but a single tree of links.
    pub fn new(robot: &'a Robot, source_name: &str) -> Result<LinkTree<'a>, UrdfError> {
        let not_tree = |detail: String| UrdfError::NotATree {
            source_name: source_name.to_string(),
            detail,
        };
        if robot.links.is_empty() {
            return Err(UrdfError::NoLinks {
                source_name: source_name.to_string(),
            });
        }
        let mut by_name = BTreeMap::new();
        for (i, link) in robot.links.iter().enumerate() {
            if by_name.insert(link.name.as_str(), i).is_some() {
                return Err(not_tree(format!("link {:?} is defined twice", link.name)));
            }
        }
        let mut parent_joint = vec![None; robot.links.len()];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
        for (j, joint) in robot.joints.iter().enumerate() {
            let find = |name: &str, role: &str| {
                by_name.get(name).copied().ok_or_else(|| {
                    not_tree(format!(
                        "joint {:?} names {role} link {name:?}, which does not exist",
                        joint.name
                    ))
                })
            };
            let parent = find(&joint.parent.link, "parent")?;
            let child = find(&joint.child.link, "child")?;
            if parent_joint[child].replace(j).is_some() {
                return Err(not_tree(format!(
                    "link {:?} is the child of two joints",
                    joint.child.link
                )));
            }
            children[parent].push(child);
        }
        let roots: Vec<usize> = (0..robot.links.len())
            .filter(|&i| parent_joint[i].is_none())
            .collect();
        let &[root] = roots.as_slice() else {
            let names: Vec<&str> = roots
                .iter()
                .map(|&i| robot.links[i].name.as_str())
                .collect();
            return Err(not_tree(format!(
                "expected exactly one root link, found {} ({})",
                roots.len(),
                names.join(", ")
            )));
        };
        let mut in_root = vec![None; robot.links.len()];
        in_root[root] = Some(Transform3::IDENTITY);
        let mut stack = vec![root];
        while let Some(link) = stack.pop() {
            let here = in_root[link].expect("pushed links have poses");
            for &child in &children[link] {
                let joint = &robot.joints[parent_joint[child].expect("child has a joint")];
                let origin = Transform3::from_xyz_rpy(joint.origin.xyz.0, joint.origin.rpy.0);
                in_root[child] = Some(here.compose(&origin));
                stack.push(child);
            }
        }
        let in_root: Option<Vec<Transform3>> = in_root.into_iter().collect();
        let in_root = in_root.ok_or_else(|| not_tree("the joints contain a cycle".to_string()))?;
        Ok(LinkTree {
            robot,
            by_name,
            parent_joint,
            in_root,
        })
    }

    /// The parsed robot.
    pub fn robot(&self) -> &'a Robot {
        self.robot
    }

    /// Index of the link called `name`.
    pub fn link(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }

    /// Index of the root link.
    pub fn root(&self) -> usize {
        (0..self.parent_joint.len())
            .find(|&i| self.parent_joint[i].is_none())
            .expect("checked in new")
    }

    /// Pose of link `link` expressed in the frame of link `frame`.
    pub fn pose_in(&self, link: usize, frame: usize) -> Transform3 {
        self.in_root[frame].inverse().compose(&self.in_root[link])
    }

    /// The joints on the tree path between links `a` and `b` (from `a` up to their common
    /// ancestor, then from `b` up to it).
    pub fn joints_between(&self, a: usize, b: usize) -> Vec<usize> {
        let up_a = self.ancestors(a);
        let up_b = self.ancestors(b);
        // The lowest common ancestor is the first of a's ancestors that is also b's.
        let lca = *up_a.iter().find(|l| up_b.contains(l)).expect("same tree");
        let joints_below = |chain: &[usize]| -> Vec<usize> {
            chain
                .iter()
                .take_while(|&&l| l != lca)
                .filter_map(|&l| self.parent_joint[l])
                .collect()
        };
        let mut out = joints_below(&up_a);
        out.extend(joints_below(&up_b));
        out
    }

    /// The non-fixed joints on the path between links `a` and `b`, in path order.
    pub fn moving_joints_between(&self, a: usize, b: usize) -> Vec<usize> {
        self.joints_between(a, b)
            .into_iter()
            .filter(|&j| self.robot.joints[j].joint_type != JointType::Fixed)
            .collect()
    }

    /// The first joint on the path between `a` and `b` that cannot be taken at its zero
    /// position as part of a rigid chain: anything but fixed, prismatic or revolute (a bounded
    /// suspension or a joint held at zero). Continuous, floating and planar joints move freely,
    /// so what hangs on them is not carried by the chassis in a fixed pose.
    pub fn first_unfollowable_joint_between(&self, a: usize, b: usize) -> Option<usize> {
        self.joints_between(a, b).into_iter().find(|&j| {
            !matches!(
                self.robot.joints[j].joint_type,
                JointType::Fixed | JointType::Prismatic | JointType::Revolute
            )
        })
    }

    /// `link`, its parent, ... up to and including the root.
    fn ancestors(&self, link: usize) -> Vec<usize> {
        let mut out = vec![link];
        let mut at = link;
        while let Some(j) = self.parent_joint[at] {
            at = self.by_name[self.robot.joints[j].parent.link.as_str()];
            out.push(at);
        }
        out
    }

    /// All link names, comma-separated (for error messages).
    pub fn link_names(&self) -> String {
        let names: Vec<&str> = self.robot.links.iter().map(|l| l.name.as_str()).collect();
        names.join(", ")
    }
}
