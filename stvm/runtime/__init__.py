"""stvm.runtime"""
