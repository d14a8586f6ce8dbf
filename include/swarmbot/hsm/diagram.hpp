// SPDX-License-Identifier: MIT
#pragma once
// Print a machine's diagram from its compile-time introspection, as Graphviz DOT or Mermaid.
// The diagram is generated from the same tables the engine runs on, so it cannot drift from
// the code. Output goes to any sink callable as `sink(const char*)` (no iostream needed).

#include <cstddef>
#include <cstdio>

#include "swarmbot/hsm/machine.hpp"

namespace swarmbot::hsm {

namespace detail {
template <class Sink>
void put_id(Sink& out, const char* prefix, StateId id) {
    char digits[4];
    std::snprintf(digits, sizeof digits, "%u", static_cast<unsigned>(id));
    out(prefix);
    out(digits);
}
template <class Sink>
void put_indent(Sink& out, int level) {
    for (int i = 0; i < level; ++i) out("  ");
}
// Leaf a DOT edge attaches to for a (possibly composite) state: its initial leaf.
template <class M>
constexpr StateId representative_leaf(StateId s) {
    while (!M::is_leaf(s)) s = M::initial_child(s);
    return s;
}

template <class M, class Sink>
void dot_state(Sink& out, StateId s, int level) {
    put_indent(out, level);
    if (M::is_leaf(s)) {
        put_id(out, "s", s);
        out(" [label=\"");
        out(M::state_name(s));
        out("\"");
        if (s == M::initial_state() && M::parent(s) == no_state) out(", peripheries=2");
        out("];\n");
        return;
    }
    put_id(out, "subgraph cluster_", s);
    out(" {\n");
    put_indent(out, level + 1);
    out("label=\"");
    out(M::state_name(s));
    out("\";\n");
    for (StateId c = 0; c < M::state_count; ++c) {
        if (M::parent(c) == s) dot_state<M>(out, c, level + 1);
    }
    put_indent(out, level);
    out("}\n");
}

template <class M, class Sink>
void mermaid_state(Sink& out, StateId s, int level) {
    put_indent(out, level);
    out("state \"");
    out(M::state_name(s));
    out("\" as ");
    put_id(out, "s", s);
    if (M::is_leaf(s)) {
        out("\n");
        return;
    }
    out(" {\n");
    put_indent(out, level + 1);
    out("[*] --> ");
    put_id(out, "s", M::initial_child(s));
    out("\n");
    for (StateId c = 0; c < M::state_count; ++c) {
        if (M::parent(c) == s) mermaid_state<M>(out, c, level + 1);
    }
    put_indent(out, level);
    out("}\n");
}
}  // namespace detail

// Graphviz DOT: composites are clusters; an edge to or from a composite attaches to its initial
// leaf and is clipped at the cluster's border (compound=true); the initial state has a double border;
// labelled edges (hsm::labelled) are dashed and carry their label.
template <class M, class Sink>
void write_dot(Sink&& out, const char* title) {
    out("digraph \"");
    out(title);
    out("\" {\n  compound=true;\n  rankdir=LR;\n  node [shape=box, style=rounded];\n");
    for (StateId s = 0; s < M::state_count; ++s) {
        if (M::parent(s) == no_state) detail::dot_state<M>(out, s, 1);
    }
    out("  start [shape=point];\n  start -> ");
    detail::put_id(out, "s", detail::representative_leaf<M>(M::initial_state()));
    out(";\n");
    for (const Edge& e : edges<M>()) {
        out("  ");
        detail::put_id(out, "s", detail::representative_leaf<M>(e.from));
        out(" -> ");
        detail::put_id(out, "s", detail::representative_leaf<M>(e.to));
        bool attr = false;
        if (!M::is_leaf(e.from)) {
            out(" [ltail=");
            detail::put_id(out, "cluster_", e.from);
            attr = true;
        }
        if (!M::is_leaf(e.to)) {
            out(attr ? ", lhead=" : " [lhead=");
            detail::put_id(out, "cluster_", e.to);
            attr = true;
        }
        if (e.label != nullptr) {
            out(attr ? ", style=dashed, label=\"" : " [style=dashed, label=\"");
            out(e.label);
            out("\"");
            attr = true;
        }
        out(attr ? "];\n" : ";\n");
    }
    out("}\n");
}

// Mermaid stateDiagram-v2: composites are nested `state ... { }` blocks; labelled edges carry
// their label (plain edges have none).
template <class M, class Sink>
void write_mermaid(Sink&& out, const char* title) {
    out("---\ntitle: ");
    out(title);
    out("\n---\nstateDiagram-v2\n");
    for (StateId s = 0; s < M::state_count; ++s) {
        if (M::parent(s) == no_state) detail::mermaid_state<M>(out, s, 1);
    }
    out("  [*] --> ");
    detail::put_id(out, "s", M::initial_state());
    out("\n");
    for (const Edge& e : edges<M>()) {
        out("  ");
        detail::put_id(out, "s", e.from);
        out(" --> ");
        detail::put_id(out, "s", e.to);
        if (e.label != nullptr) {
            out(" : ");
            out(e.label);
        }
        out("\n");
    }
}

}  // namespace swarmbot::hsm
