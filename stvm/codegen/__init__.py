"""stvm.codegen"""
