"""stvm.semantics"""
