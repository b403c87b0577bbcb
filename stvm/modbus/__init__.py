"""stvm.modbus"""
