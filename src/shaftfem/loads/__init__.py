"""Loads from a vehicle: the vehicle and drivetrain sections turned into typed load cases, the
paper's acceleration model (time to speed, duty hours) and a kart lap as a duty block.
"""
