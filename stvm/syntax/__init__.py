"""stvm.syntax"""
