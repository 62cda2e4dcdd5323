//! Pairs of the cyclic-cell items (`robot NAME: cyclic { … }`, `lag`, `compatible`,
//! `collision`) to [`ast`](super::super::ast) nodes.

use pest::iterators::Pair;

use super::{Builder, PResult, Rule};
use crate::syntax::ast::*;

impl Builder {
    pub(super) fn integer(&self, p: Pair<Rule>) -> Integer {
        Integer {
            text: p.as_str().to_string(),
            span: self.span(&p),
        }
    }

    /// `id N` (the pair of `id_clause`).
    fn id_clause(&self, p: Pair<Rule>) -> PResult<Integer> {
        let span = self.span(&p);
        let mut it = self.kids(p);
        Ok(self.integer(self.next(&mut it, span)?))
    }

    /// An `id N` next in `it`, if there is one.
    fn opt_id<'i>(
        &self,
        it: &mut std::iter::Peekable<impl Iterator<Item = Pair<'i, Rule>>>,
    ) -> PResult<Option<Integer>> {
        match it.next_if(|c| c.as_rule() == Rule::id_clause) {
            Some(c) => self.id_clause(c).map(Some),
            None => Ok(None),
        }
    }

    pub(super) fn alt_ref(&self, p: Pair<Rule>) -> PResult<AltRef> {
        let span = self.span(&p);
        let mut it = self.kids(p);
        let node = self.node(self.next(&mut it, span)?)?;
        let point = self.ident(self.next(&mut it, span)?);
        let to = it.next().map(|t| self.ident(t));
        Ok(AltRef {
            node,
            point,
            to,
            span,
        })
    }

    pub(super) fn cyclic_robot(&self, p: Pair<Rule>) -> PResult<CyclicRobot> {
        let span = self.span(&p);
        let mut it = self.kids(p);
        let name = self.ident(self.next(&mut it, span)?);
        let mut items = Vec::new();
        for c in it {
            items.push(match c.as_rule() {
                Rule::cyclic_modes => {
                    let ms = self.span(&c);
                    let modes = self
                        .kids(c)
                        .map(|m| self.cyclic_mode(m))
                        .collect::<PResult<Vec<_>>>()?;
                    CyclicItem::Modes(modes, ms)
                }
                Rule::stay => CyclicItem::Stay(self.stay(c)?),
                Rule::travel => CyclicItem::Move(self.travel(c)?),
                _ => return Err(self.unexpected(&c)),
            });
        }
        Ok(CyclicRobot { name, items, span })
    }

    fn cyclic_mode(&self, p: Pair<Rule>) -> PResult<CyclicMode> {
        let span = self.span(&p);
        let mut it = self.kids(p).peekable();
        let name = self.ident(self.next(&mut it, span)?);
        let id = self.opt_id(&mut it)?;
        let after = self.quantity(self.next(&mut it, span)?)?;
        let power = match it.next() {
            Some(q) => Some(self.quantity(q)?),
            None => None,
        };
        Ok(CyclicMode {
            name,
            id,
            after,
            power,
            span,
        })
    }

    fn stay(&self, p: Pair<Rule>) -> PResult<Stay> {
        let span = self.span(&p);
        let mut it = self.kids(p).peekable();
        let name = self.ident(self.next(&mut it, span)?);
        let id = self.opt_id(&mut it)?;
        let time = self.next(&mut it, span)?;
        let ts = self.span(&time);
        let mut ti = time.into_inner();
        let min = self.quantity(self.next(&mut ti, ts)?)?;
        let max = match ti.next() {
            Some(q) => Some(self.quantity(q)?),
            None => None,
        };
        let mut places = Vec::new();
        let mut last = None;
        for c in it {
            match c.as_rule() {
                Rule::place => places.push(self.place(c)?),
                Rule::last => last = Some(self.span(&c)),
                _ => return Err(self.unexpected(&c)),
            }
        }
        Ok(Stay {
            name,
            id,
            min,
            max,
            places,
            last,
            span,
        })
    }

    fn place(&self, p: Pair<Rule>) -> PResult<Place> {
        let span = self.span(&p);
        let mut it = self.kids(p);
        let point = self.ident(self.next(&mut it, span)?);
        let mut id = None;
        let mut powers = Vec::new();
        for c in it {
            match c.as_rule() {
                Rule::id_clause => id = Some(self.id_clause(c)?),
                Rule::place_power => {
                    for mp in c.into_inner() {
                        let ms = self.span(&mp);
                        let mut mi = mp.into_inner();
                        let mode = self.ident(self.next(&mut mi, ms)?);
                        let q = self.quantity(self.next(&mut mi, ms)?)?;
                        powers.push((mode, q));
                    }
                }
                _ => return Err(self.unexpected(&c)),
            }
        }
        Ok(Place {
            point,
            id,
            powers,
            span,
        })
    }

    fn travel(&self, p: Pair<Rule>) -> PResult<Travel> {
        let span = self.span(&p);
        let mut it = self.kids(p).peekable();
        let name = self.ident(self.next(&mut it, span)?);
        let id = self.opt_id(&mut it)?;
        let from = self.ident(self.next(&mut it, span)?);
        let to = self.ident(self.next(&mut it, span)?);
        let mut paths = Vec::new();
        for c in it {
            let cs = self.span(&c);
            let mut ci = self.kids(c).peekable();
            let pf = self.ident(self.next(&mut ci, cs)?);
            let pt = self.ident(self.next(&mut ci, cs)?);
            let pid = self.opt_id(&mut ci)?;
            let energy = self.energy(self.next(&mut ci, cs)?)?;
            paths.push(TravelPath {
                from: pf,
                to: pt,
                id: pid,
                energy,
                span: cs,
            });
        }
        Ok(Travel {
            name,
            id,
            from,
            to,
            paths,
            span,
        })
    }
}
